/**
 * `unbend tracks --project P.json [--format csv|geojson] [--model M]`: every strip's floe
 * sightings through that strip's fit and time, as tracks and drift legs (src/tracks' writers).
 * All is computed before a byte is written, so a refusal leaves stdout empty.
 */

import { InputError, lineOfPath } from "../io";
import { floeSightings, StripProblem, stripsOf, type ProjectSighting, type StripFitter } from "../state";
import { PLANAR_TRACKS_GEOJSON, TrackInputError, buildTracks, writeTracksCsv, writeTracksGeoJson } from "../tracks";
import { memberError, memberPath, readProjectForCli, stripList, type ProjectFile } from "./strip-choice";
import { fitGiven } from "./given-fit";
import { offImage } from "./warnings";
import { checkControlCount, largeFitNotes } from "./fit-limits";
import type { OutBuffer } from "./output";
import { oneLine } from "./text";

export interface TracksArgs {
  readonly project: string;
  readonly format: "csv" | "geojson";
  /** One model for every strip (otherwise each strip's own). */
  readonly model?: string;
}

export const TRACKS_OPTIONS = ["--project", "--format", "--model"];

/** Names in a warning before "and N more". */
const NAMED = 10;
const names = (xs: readonly string[]) =>
  xs.slice(0, NAMED).join(", ") + (xs.length > NAMED ? ` and ${xs.length - NAMED} more` : "");

/** The warnings about the sightings: times and positions extrapolated, floes seen once, strips left out, per strip. */
function sightingWarnings(file: ProjectFile, sightings: readonly ProjectSighting[], once: readonly string[]): string[] {
  const out: string[] = [];
  stripsOf(file.project).forEach((s, i) => {
    const here = sightings.filter((x) => x.stripIndex === i);
    const id = here[0]?.strip;
    const late = here.filter((x) => x.timeExtrapolated).map((x) => x.floe);
    if (late.length && s.strip.time) {
      const marks = "marks" in s.strip.time ? "time marks" : "start and end";
      out.push(
        `strip ${id}: the times of ${late.length} floes lie beyond its ${marks}, extrapolated at the rate of the nearest two: ${names(late)}`,
      );
    }
    const beyond = here.filter((x) => x.beyondControls).map((x) => x.floe);
    if (beyond.length)
      out.push(
        `strip ${id}: ${beyond.length} floes lie beyond its controls (the fit extrapolates there): ${names(beyond)}`,
      );
  });
  if (once.length) out.push(`${once.length} floes are seen on one strip only, so they have no leg: ${names(once)}`);
  return out;
}

/** A StripProblem as the contract's one line, on the line of the strip's member in the file. */
const problemLine = (file: ProjectFile, e: StripProblem): InputError =>
  memberError(file, e.stripIndex, e.member, `${memberPath(file, e.stripIndex, e.member)}: ${e.what}`);

/** Run tracks on the project file's text, writing to `out`; returns stderr's warnings, or throws an InputError. */
export function runTracks(args: TracksArgs, text: string, out: OutBuffer): string {
  const file = readProjectForCli(args.project, text);
  const p = file.project;
  const geographic = p.map.kind === "geographic";
  if (args.format === "geojson" && !geographic)
    throw new InputError(
      file.path,
      lineOfPath(text, "project.map.kind") ?? 1,
      `--format geojson: ${PLANAR_TRACKS_GEOJSON}`,
    );
  const notes: string[] = [],
    cautions: string[] = [];
  const fit: StripFitter = (q, controls, model, given, index) => {
    checkControlCount(model, controls, file.path, (i) => memberError(file, index, `controls[${i}]`, "").line);
    const { fit: f, cautions: said } = fitGiven(model, controls, given);
    const id = q.strip.id ?? "S1";
    const image = q.strip.image;
    const off = image && offImage(q.controls, image.width, image.height);
    for (const w of [...said, off]) if (w) cautions.push(`strip ${id}: ${w}`);
    notes.push(...largeFitNotes(model, controls).map((n) => `strip ${id}: ${n}`));
    return f;
  };
  let placed: ReturnType<typeof floeSightings>;
  try {
    placed = floeSightings(p, { ...(args.model !== undefined ? { model: args.model } : {}), fit });
    // A file is refused at its first floe without a readable time, named by its line (the app leaves that floe out).
    if (placed.unplaced[0]) throw placed.unplaced[0];
  } catch (e) {
    if (e instanceof StripProblem) throw problemLine(file, e);
    throw e;
  }
  const { sightings, fits, frame } = placed;
  let tracks: ReturnType<typeof buildTracks>;
  try {
    tracks = buildTracks(sightings, frame, geographic);
  } catch (e) {
    if (e instanceof TrackInputError) throw new InputError(file.path, 1, e.message);
    throw e;
  }
  out.text(args.format === "csv" ? writeTracksCsv(tracks) : writeTracksGeoJson(tracks, frame));
  out.flush();
  const once = tracks.tracks.filter((t) => t.fixes.length === 1).map((t) => t.floe);
  const warnings = [
    ...(sightings.length === 0
      ? [`no target of the project carries a floe id, so there is nothing to track (strips: ${stripList(p)})`]
      : []),
    ...fits.flatMap((f) => f.fit.diagnostics.warnings.map((w) => `strip ${f.id}: ${w}`)),
    ...cautions,
    ...sightingWarnings(file, sightings, once),
    ...tracks.notes,
  ];
  const said = [
    ...new Set([...fits.flatMap((f) => (f.fit.diagnostics.notes ?? []).map((n) => `strip ${f.id}: ${n}`)), ...notes]),
  ];
  return (
    warnings.map((w) => `unbend: warning: ${oneLine(w)}\n`).join("") +
    said.map((n) => `unbend: note: ${oneLine(n)}\n`).join("")
  );
}
