/**
 * The two-pass sample (public/samples/chukchi-two-pass, docs/two-pass.md) as a project of two
 * strips: its sample.json (the simulator's neutral form) written as a version 2 project file and
 * read by the project reader, each floe sighting's true position (truth.json) as its target's truth.
 */
import { readProjectFileData } from "../state";
import type { Sample } from "./sample";
import { TWO_PASS_NAME } from "./sample-names";

export { TWO_PASS_NAME };
export const TWO_PASS_FORMAT = "unbend-two-pass-sample";
export const TWO_PASS_TRUTH_FORMAT = "unbend-two-pass-truth";

type Obj = Record<string, unknown>;

interface TwoPassStrip {
  readonly id: string;
  readonly name?: string;
  readonly image?: unknown;
  readonly line: unknown;
  readonly timeMarks?: readonly { S: number; time: string }[];
  readonly startTime?: string;
  readonly endTime?: string;
  readonly controls: readonly unknown[];
  readonly targets: readonly { id: string; floe?: string; label?: string; strip: unknown; time?: string }[];
}

interface TwoPassTruth {
  readonly format: string;
  readonly strips: readonly { id: string; sightings: readonly { floe: string; X: number; Y: number }[] }[];
}

/** A strip's time: its time marks where it has them, else its start and end. */
function timeOf(s: TwoPassStrip): Obj | undefined {
  if (s.timeMarks && s.timeMarks.length >= 2) return { marks: s.timeMarks.map(({ S, time }) => ({ S, time })) };
  if (s.startTime && s.endTime) return { start: s.startTime, end: s.endTime };
  return undefined;
}

/** One strip of sample.json as a version 2 strip, each floe's truth from truth.json's sighting on that strip. */
function stripOf(s: TwoPassStrip, truth: TwoPassTruth | undefined): Obj {
  const seen = truth?.strips.find((t) => t.id === s.id)?.sightings ?? [];
  const time = timeOf(s);
  return {
    id: s.id,
    ...(s.name !== undefined ? { name: s.name } : {}),
    model: "flightpath",
    ...(s.image !== undefined ? { image: s.image } : {}),
    line: s.line,
    ...(time ? { time } : {}),
    controls: s.controls,
    targets: s.targets.map((t) => {
      const at = t.floe === undefined ? undefined : seen.find((x) => x.floe === t.floe);
      return { ...t, ...(at ? { truth: [at.X, at.Y] } : {}) };
    }),
  };
}

/**
 * Read the two-pass sample: `text` is sample.json, `truthText` truth.json (without it, no
 * truth). The first strip opens current. Throws on a file of another format, and as the project
 * reader does (with the JSON path) on what it refuses.
 */
export function readTwoPassSample(text: string, truthText?: string): Sample {
  const data = JSON.parse(text) as { format?: string; name: string; map: unknown; strips: TwoPassStrip[] };
  if (data.format !== TWO_PASS_FORMAT) throw new Error(`sample.json: format should be "${TWO_PASS_FORMAT}"`);
  const truth = truthText === undefined ? undefined : (JSON.parse(truthText) as TwoPassTruth);
  if (truth && truth.format !== TWO_PASS_TRUTH_FORMAT)
    throw new Error(`truth.json: format should be "${TWO_PASS_TRUTH_FORMAT}"`);
  const file = {
    format: "unbend-project",
    version: 2,
    project: {
      name: data.name,
      map: data.map,
      current: data.strips[0]?.id,
      strips: data.strips.map((s) => stripOf(s, truth)),
    },
  };
  const { project } = readProjectFileData(file);
  return { name: project.name, project };
}
