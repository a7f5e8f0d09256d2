/**
 * A project's floe sightings: every target that carries a floe id, on every strip, placed on the
 * map through its strip's fit and in time by its own time or its strip's (what src/tracks takes;
 * the command line's `tracks` and the app's tracks table start here).
 */
import {
  FitError,
  fitModel,
  fitErrors,
  givenOptions,
  parseInstant,
  type Control,
  type Given,
  type Transform,
} from "../geometry";

import type { MapFrame } from "../crs";
import type { Pixel } from "../strip";
import { deriveFrames, mapFrameOf, targetsST, type Project, type Strip } from "./project";
import { targetTime, type TargetTime } from "./floes";
import { givenOf, stripIdOf, stripsOf, withStrips } from "./strips";

/** One floe seen on one strip: a src/tracks Sighting, and where it came from. */
export interface ProjectSighting {
  readonly floe: string;
  /** The strip's id. */
  readonly strip: string;
  /** ISO 8601 with a zone: the target's own, or its strip's at its S. */
  readonly time: string;
  /** Planar map position (the map frame's units). */
  readonly X: number;
  readonly Y: number;
  /** 1-sigma per coordinate, map units: the targets table's error estimate (interpolatedErrors) / sqrt 2, where the fit has one. */
  readonly sigma?: number;
  /** The target's id, and its place in stripsOf and in its strip's targets. */
  readonly target: string;
  readonly stripIndex: number;
  readonly targetIndex: number;
  readonly timeFrom: "target" | "strip";
  /** The time was extrapolated beyond the strip's time marks. */
  readonly timeExtrapolated: boolean;
  /** The position lies beyond the strip's controls (the fit extrapolates there). */
  readonly beyondControls: boolean;
}

/** A strip fitted for its sightings. */
export interface StripFit {
  readonly index: number;
  readonly id: string;
  readonly model: string;
  readonly fit: Transform;
}

/**
 * Something on one strip that keeps its sightings from being placed: `member` is the JSON path
 * within the strip as version 2 has it ("controls[2]", "targets[0].time", "time", "line");
 * `target`, the id of the one target it keeps out, where it is one target's (its time).
 */
export class StripProblem extends Error {
  override readonly name = "StripProblem";
  constructor(
    readonly stripIndex: number,
    readonly strip: string,
    readonly member: string,
    readonly what: string,
    readonly target?: string,
  ) {
    super(`strip ${strip}: ${member ? `${member}: ` : ""}${what}`);
  }
}

/** How a strip is fitted: its project (the strip current), its controls, the model, the k and crab it gives, its place in stripsOf. */
export type StripFitter = (
  strip: Project,
  controls: readonly Control[],
  model: string,
  given: Given,
  index: number,
) => Transform;

const defaultFitter: StripFitter = (_p, controls, model, given) => fitModel(model, controls, givenOptions(given));

/** Strip `index` of `strips` (p's) with its frames and its fit; throws StripProblem where it cannot be placed. */
function fitStrip(
  p: Project,
  strips: readonly Strip[],
  index: number,
  model: string,
  fitter: StripFitter,
): { frames: ReturnType<typeof deriveFrames>; fit: Transform } {
  const s = strips[index]!,
    id = stripIdOf(s);
  const q = withStrips(p, strips, index);
  let frames: ReturnType<typeof deriveFrames>;
  try {
    frames = deriveFrames(q);
  } catch (e) {
    // The flight line was checked on reading: what is left is a CRS that does not hold at a control.
    throw new StripProblem(index, id, "controls", (e as Error).message);
  }
  try {
    return { frames, fit: fitter(q, frames.controls, model, givenOf(s), index) };
  } catch (e) {
    if (!(e instanceof FitError)) throw e;
    throw new StripProblem(index, id, e.index === undefined ? "controls" : `controls[${e.index}]`, e.message);
  }
}

/**
 * Where the planar map point (X, Y), in the sightings' frame (mapFrameOf, as floeSightings gives
 * them), lies on strip `id`: its S and t through that strip's fit's inverse (its own model and
 * k), and the image pixel there. Undefined for no such strip; throws StripProblem where the strip
 * cannot be fitted. `beyondControls`: the inverse lands beyond the strip's controls.
 */
export function stripPixelAt(
  p: Project,
  id: string,
  X: number,
  Y: number,
  fitter: StripFitter = defaultFitter,
): { pixel: Pixel; S: number; t: number; beyondControls: boolean } | undefined {
  const strips = stripsOf(p),
    index = strips.findIndex((s) => stripIdOf(s) === id);
  if (index < 0) return undefined;
  const { frames, fit } = fitStrip(p, strips, index, strips[index]!.model, fitter);
  const at = fit.toImage(X, Y);
  const [col, row] = frames.strip.toPixel(at.S, at.t);
  return { pixel: [col, row], S: at.S, t: at.t, beyondControls: at.extrapolated };
}

/**
 * When floe target `target` (the `i`-th of strip `index`, id `id`, at `S` along it) was seen, or
 * the StripProblem that keeps it out: no time, or one that cannot be read (its own, or its strip's).
 */
function sightingTime(
  s: Strip,
  index: number,
  id: string,
  target: Strip["targets"][number],
  i: number,
  S: number,
): Extract<TargetTime, { time: string }> | StripProblem {
  const when = targetTime(s, target, S);
  const problem = (member: string, what: string) => new StripProblem(index, id, member, what, target.id);
  if (when === undefined)
    return problem(
      `targets[${i}]`,
      `floe ${target.floe} has no time: give the target its time, or the strip its start and end (or time marks)`,
    );
  if ("problem" in when) return problem(when.member === "time" ? `targets[${i}].time` : "time", when.problem);
  const instant = parseInstant(when.time);
  if (instant instanceof Error) return problem(`targets[${i}].time`, instant.message);
  return when;
}

/** How floeSightings treats a strip it cannot place: refuse the project (the command line), or leave the strip out (the app). */
export type RefusedStrips = "throw" | "leave out";

/**
 * Every sighting of the project (strips in order, targets in order), from each strip that has a
 * target with a floe id: that strip fitted with `model` (else its own) and its own k. One map
 * frame for all (mapFrameOf: a local projection centred on every strip's controls). A strip it
 * cannot place (a bad frame, a refused fit) throws its StripProblem, or with `refused: "leave
 * out"` is left out alone, its StripProblem (without `target`) in `refused`, so a strip still
 * being set up costs its own floes' legs, not every strip's. A floe target without a time, or
 * with one that cannot be read, is left out alone, its StripProblem (with `target`) in
 * `unplaced`, so one bad time costs that floe's legs, not every floe's.
 */
export function floeSightings(
  p: Project,
  options: { readonly model?: string; readonly fit?: StripFitter; readonly refused?: RefusedStrips } = {},
): {
  sightings: ProjectSighting[];
  fits: StripFit[];
  frame: MapFrame;
  unplaced: StripProblem[];
  refused: StripProblem[];
} {
  const strips = stripsOf(p);
  const fitter = options.fit ?? defaultFitter;
  const sightings: ProjectSighting[] = [],
    fits: StripFit[] = [],
    unplaced: StripProblem[] = [],
    refused: StripProblem[] = [];
  const frame = mapFrameOf(p);
  strips.forEach((s, index) => {
    const id = stripIdOf(s);
    const floes = s.targets.flatMap((t, i) => (t.floe !== undefined ? [{ t, i }] : []));
    if (floes.length === 0) return;
    const model = options.model ?? s.model;
    let placed: ReturnType<typeof fitStrip>;
    try {
      placed = fitStrip(p, strips, index, model, fitter);
    } catch (e) {
      if (options.refused === "leave out" && e instanceof StripProblem) return void refused.push(e);
      throw e;
    }
    const { frames, fit } = placed;
    fits.push({ index, id, model, fit });
    const { S, t } = targetsST(
      floes.map((f) => f.t),
      frames.strip,
    );
    // The targets table's estimate (a 2-D error) over sqrt 2: the 1-sigma per coordinate.
    const errors = fitErrors(
      fit.diagnostics,
      frames.controls.filter((c) => c.enabled !== false),
      S,
      t,
    );
    floes.forEach(({ t: target, i }, j) => {
      const when = sightingTime(s, index, id, target, i, S[j]!);
      if (when instanceof StripProblem) return void unplaced.push(when);
      const at = fit.toMap(S[j]!, t[j]!);
      sightings.push({
        floe: target.floe!,
        strip: id,
        time: when.time,
        X: at.X,
        Y: at.Y,
        ...(Number.isFinite(errors[j]) && errors[j]! > 0 ? { sigma: errors[j]! / Math.SQRT2 } : {}),
        target: target.id,
        stripIndex: index,
        targetIndex: i,
        timeFrom: when.from,
        timeExtrapolated: when.extrapolated,
        beyondControls: at.extrapolated,
      });
    });
  });
  return { sightings, fits, frame, unplaced, refused };
}
