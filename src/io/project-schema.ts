import * as v from "valibot";
import { crabProblem, MODELS, scaleMagnitudeProblem } from "../geometry";
import { resolveCrs } from "../crs";
import { flightLineProblem } from "../strip";
import { dataUrlProblem, imageSrcProblem } from "./data-url";
import { validateTileUrl } from "./tiles";

/**
 * The project file, versions 2 (many strips) and 1 (one), as valibot schemas (valibot builds plain closures: no eval or
 * `new Function`, so it runs under the page's `script-src 'self'`). Every message is written to
 * follow a JSON path: "project.controls[1].map[0]: should be a finite number".
 */

/** Longest text a name, id, label or CRS field may hold. */
export const MAX_ID = 64,
  MAX_NAME = 200,
  MAX_TEXT = 2000;
/** Strips a project may hold: the paper's authors had ten of one coast; a season's survey a few hundred. */
export const MAX_STRIPS = 1000;

const finite = v.pipe(v.number("should be a finite number"), v.finite("should be a finite number"));
const positive = v.pipe(finite, v.gtValue(0, "should be positive"));
const text = (max: number) => v.pipe(v.string("should be text"), v.maxLength(max, `is longer than ${max} characters`));
const pair = v.pipe(
  v.array(finite, "should be a pair of numbers [a, b]"),
  v.length(2, "should be a pair of numbers [a, b]"),
  v.transform((a) => [a[0]!, a[1]!] as const),
);
const numbers = <N extends number>(n: N, what: string) =>
  v.pipe(v.array(finite, `should be ${what}`), v.length(n, `should be ${what}`));
const bool = v.boolean("should be true or false");
/** A check that reports `problem`'s sentence, or nothing when it returns undefined. */
const problem = <T>(f: (x: T) => string | undefined) =>
  v.rawCheck<T>(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const why = f(dataset.value);
    if (why !== undefined) addIssue({ message: why });
  });

const src = v.pipe(text(Number.MAX_SAFE_INTEGER), problem<string>(imageSrcProblem));
const data = v.pipe(v.string("should be text"), problem<string>(dataUrlProblem));

/** An image: where it is (`src`), a stored blob's key, or the image itself (`data`, a data: URL). */
const imageEntries = {
  name: text(MAX_NAME),
  width: positive,
  height: positive,
  src: v.optional(src),
  key: v.optional(text(MAX_TEXT)),
  data: v.optional(data),
};
const image = v.object(imageEntries, "should be an object");

const line = v.pipe(
  v.object({ p0: pair, p1: pair, mirrored: bool, pixelAlong: finite, pixelAcross: finite }, "should be an object"),
  problem(flightLineProblem),
);

const world = v.pipe(
  numbers(6, "the six numbers of a world file"),
  problem((w: number[]) =>
    w[0]! * w[3]! - w[1]! * w[2]! === 0 ? "places the image on a line (its determinant is 0)" : undefined,
  ),
  v.transform((w) => w as unknown as readonly [number, number, number, number, number, number]),
);
const bounds = v.pipe(
  numbers(4, "[west, south, east, north]"),
  problem((b: number[]) =>
    b[0]! < b[2]! && b[1]! < b[3]! ? undefined : "west should be below east and south below north",
  ),
  v.transform((b) => b as unknown as readonly [number, number, number, number]),
);

const crs = v.pipe(
  text(MAX_TEXT),
  problem((s: string) => {
    if (s.trim() === "") return undefined;
    const r = resolveCrs(s);
    return r instanceof Error ? r.message : undefined;
  }),
);
const tileUrl = v.pipe(text(MAX_TEXT), problem(validateTileUrl));

const map = v.variant(
  "kind",
  [
    v.object({
      kind: v.literal("planar"),
      kmPerUnit: positive,
      units: text(MAX_ID),
      image: v.optional(v.object({ ...imageEntries, world }, "should be an object")),
    }),
    v.object({
      kind: v.literal("geographic"),
      crs,
      tiles: v.object({ url: tileUrl, attribution: text(MAX_TEXT) }, "should be an object"),
      raster: v.optional(v.object({ ...imageEntries, bounds }, "should be an object")),
    }),
  ],
  'should be "planar" or "geographic"',
);

/** Ids must be present and unique: the issue lands on the second use, "[3].id: 'A' is used twice". */
const uniqueIds = <T extends { id: string }>() =>
  v.rawCheck<T[]>(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const seen = new Set<string>();
    dataset.value.forEach((x, i) => {
      const path: [v.IssuePathItem, ...v.IssuePathItem[]] = [
        { type: "array", origin: "value", input: dataset.value, key: i, value: x },
        { type: "object", origin: "value", input: x as unknown as Record<string, unknown>, key: "id", value: x.id },
      ];
      if (x.id === "") addIssue({ message: "is empty", path });
      else if (seen.has(x.id)) addIssue({ message: `'${x.id}' is used twice`, path });
      seen.add(x.id);
    });
  });

const control = v.object(
  { id: text(MAX_ID), strip: pair, map: pair, enabled: v.optional(bool, true) },
  "should be an object",
);
const target = v.object(
  {
    id: text(MAX_ID),
    label: v.optional(text(MAX_NAME)),
    floe: v.optional(text(MAX_ID)),
    time: v.optional(text(MAX_ID)),
    strip: pair,
    truth: v.optional(pair),
  },
  "should be an object",
);

const modelNames = Object.keys(MODELS);
const model = v.pipe(
  text(MAX_ID),
  problem((m: string) => (Object.hasOwn(MODELS, m) ? undefined : `'${m}' is not a model (${modelNames.join(", ")})`)),
);

/** The `project` member of a version 1 file. */
export const ProjectSchema = v.object(
  {
    name: text(MAX_NAME),
    model,
    k: v.optional(v.pipe(positive, problem(scaleMagnitudeProblem))),
    strip: v.object({ image: v.optional(image), line }, "should be an object"),
    map,
    controls: v.pipe(v.array(control, "should be a list"), uniqueIds()),
    targets: v.pipe(v.array(target, "should be a list"), uniqueIds()),
  },
  "should be an object",
);

/** The project as the schema reads it (the state's Project is checked against this type). */
export type ProjectData = v.InferOutput<typeof ProjectSchema>;

/** Marks a strip's time may hold: one a kilometre of a 1,000 km strip is far more than a film carries. */
export const MAX_MARKS = 10_000;

/**
 * A strip's time: `start` and `end` (at the flight line's P0 and P1), or `marks` at chosen S.
 * Their order and zones are checked with the flight line (strip/clock.ts's stripTimeProblem).
 */
const stripTime = v.pipe(
  v.object(
    {
      start: v.optional(text(MAX_ID)),
      end: v.optional(text(MAX_ID)),
      marks: v.optional(
        v.pipe(
          v.array(v.object({ S: finite, time: text(MAX_ID) }, "should be an object"), "should be a list"),
          v.maxLength(MAX_MARKS, `should hold at most ${MAX_MARKS} marks`),
        ),
      ),
    },
    "should be an object",
  ),
  v.rawCheck<{
    start?: string | undefined;
    end?: string | undefined;
    marks?: { S: number; time: string }[] | undefined;
  }>(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const t = dataset.value;
    const at = (key: string): [v.IssuePathItem] => [
      { type: "object", origin: "value", input: t as Record<string, unknown>, key, value: undefined },
    ];
    if (t.marks !== undefined && t.start !== undefined)
      addIssue({ message: "give start and end, or marks, not both", path: at("start") });
    else if (t.marks === undefined)
      for (const key of ["start", "end"] as const)
        if (t[key] === undefined) {
          addIssue({ message: "is missing (give start and end, or marks at chosen S)", path: at(key) });
          break;
        }
  }),
  v.transform((t) => (t.marks !== undefined ? { marks: t.marks } : { start: t.start!, end: t.end! })),
);

/** A strip of a version 2 file: its id (left out only when it is the one strip), name, model, k, crab, image, line, time and points. */
const stripEntry = v.object(
  {
    id: v.optional(text(MAX_ID)),
    name: v.optional(text(MAX_NAME)),
    model,
    k: v.optional(v.pipe(positive, problem(scaleMagnitudeProblem))),
    crabDegrees: v.optional(v.pipe(finite, problem(crabProblem))),
    image: v.optional(image),
    line,
    time: v.optional(stripTime),
    controls: v.pipe(v.array(control, "should be a list"), uniqueIds()),
    targets: v.pipe(v.array(target, "should be a list"), uniqueIds()),
  },
  "should be an object",
);

/** The `project` member of a version 2 file: one map, a list of strips, the current one by id. */
export const ProjectV2Schema = v.object(
  {
    name: text(MAX_NAME),
    map,
    current: v.optional(text(MAX_ID)),
    strips: v.pipe(
      v.array(stripEntry, "should be a list"),
      v.minLength(1, "should hold one strip at least"),
      v.maxLength(MAX_STRIPS, `should hold at most ${MAX_STRIPS} strips`),
    ),
  },
  "should be an object",
);
export type ProjectV2 = v.InferOutput<typeof ProjectV2Schema>;
export type StripData = ProjectV2["strips"][number];

/**
 * Version 0: the autosave the first app slice wrote (no `format` member): the strip frame and a
 * planar map in units, `{version: 1, project: {model, kmPerUnit, controls: [{id, S, t, X, Y,
 * enabled?}], targets: [{id, S, t, measured?: {X, Y}}]}}`.
 */
export const ProjectV0Schema = v.object(
  {
    model,
    kmPerUnit: positive,
    controls: v.pipe(
      v.array(
        v.object(
          { id: text(MAX_ID), S: finite, t: finite, X: finite, Y: finite, enabled: v.optional(bool, true) },
          "should be an object",
        ),
        "should be a list",
      ),
      uniqueIds(),
    ),
    targets: v.pipe(
      v.array(
        v.object(
          {
            id: text(MAX_ID),
            S: finite,
            t: finite,
            measured: v.optional(v.object({ X: finite, Y: finite }, "should be an object")),
          },
          "should be an object",
        ),
        "should be a list",
      ),
      uniqueIds(),
    ),
  },
  "should be an object",
);
export type ProjectV0 = v.InferOutput<typeof ProjectV0Schema>;
