/**
 * What the wandering flight's seven controls can tell of its track: the best linear predictor of
 * the track (its position and heading along S) from the controls' map positions, trained by least
 * squares on the simulator's own wander (wandering7 at other seeds), against flightpath and
 * ling1978 on the seeds of docs/accuracy.md. It knows what no model is told (the wander's periods
 * and size): a reference for a heading prior that matched them, not a bound (a model is not
 * linear in the controls). Each flight is taken in its chord frame (the first control at the
 * origin, the last on +X), as a model has it: every flight of the simulator takes off at the
 * origin heading east, which a predictor in the map's frame learns, and so knows the track 5 km
 * before the first control (`takeoff`, the last argument, keeps that frame for comparison).
 * docs/flightpath-choices.md, "The heading prior at the ends". Not part of npm test (a minute or
 * two): `npx tsx scripts/wander-oracle.ts [first-last seed] [training flights] [chord|takeoff]`.
 */
import { fitModel } from "../src/geometry";
import { cholesky } from "../src/geometry/spd";
import { wandering7, type Scenario } from "../src/sim";
import { errorSums, ling1978Best, type MapFn } from "./targets";

/** The track is predicted every GRID_STEP km of S over [GRID_FROM, GRID_TO] (the controls' 5-125 and a margin). */
const GRID_FROM = 4,
  GRID_TO = 126,
  GRID_STEP = 0.25;
/** Training flights are seeds from here on, far from every seed the reports use. */
const TRAIN_SEED = 200_000;
/** The heading by central differences over this step of S (km). */
const HEADING_STEP = 1e-4;

const grid = Array.from(
  { length: Math.round((GRID_TO - GRID_FROM) / GRID_STEP) + 1 },
  (_, j) => GRID_FROM + j * GRID_STEP,
);

/** Where a flight is taken: origin and angle (rad) of its frame in the map's. */
interface Frame {
  readonly X: number;
  readonly Y: number;
  readonly angle: number;
}

/** Which frame the predictor works in (the script's last argument). */
const BY_TAKEOFF = process.argv[4] === "takeoff";

/** The flight's frame: its chord's (first control at the origin, the last on +X), or the map's itself. */
function frameOf(sc: Scenario): Frame {
  const a = sc.controls[0]!,
    b = sc.controls[sc.controls.length - 1]!;
  return BY_TAKEOFF ? { X: 0, Y: 0, angle: 0 } : { X: a.X, Y: a.Y, angle: Math.atan2(b.Y - a.Y, b.X - a.X) };
}

/** A map point in frame f, and back. */
function into(f: Frame, X: number, Y: number): [number, number] {
  const c = Math.cos(f.angle),
    s = Math.sin(f.angle);
  return [(X - f.X) * c + (Y - f.Y) * s, -(X - f.X) * s + (Y - f.Y) * c];
}
function outOf(f: Frame, x: number, y: number): { X: number; Y: number } {
  const c = Math.cos(f.angle),
    s = Math.sin(f.angle);
  return { X: f.X + x * c - y * s, Y: f.Y + x * s + y * c };
}

/**
 * The predictor's inputs: 1, then the controls' x and y in the flight's frame, less those the
 * chord frame makes 0 (the first control's x and y, the last's y).
 */
function inputs(sc: Scenario): number[] {
  const f = frameOf(sc),
    xy = sc.controls.flatMap((c) => into(f, c.X, c.Y));
  return [1, ...(BY_TAKEOFF ? xy : [...xy.slice(2, -2), xy[xy.length - 2]!])];
}

/** The true track on the grid in the flight's frame: x, y and the heading at each S. */
function track(sc: Scenario): Float64Array {
  const f = frameOf(sc),
    out = new Float64Array(3 * grid.length);
  grid.forEach((s, j) => {
    const p = sc.flight.toMap(s, 0),
      a = sc.flight.toMap(s - HEADING_STEP, 0),
      b = sc.flight.toMap(s + HEADING_STEP, 0);
    out.set([...into(f, p.X, p.Y), Math.atan2(b.Y - a.Y, b.X - a.X) - f.angle], 3 * j);
  });
  return out;
}

/** Least squares B (inputs x outputs) over the training flights, by the normal equations (spd.ts's Cholesky). */
function train(flights: number): { B: Float64Array; D: number; O: number } {
  const D = inputs(wandering7({ seed: TRAIN_SEED })).length,
    O = 3 * grid.length;
  const A = new Float64Array(D * D),
    R = new Float64Array(D * O);
  for (let k = 0; k < flights; k++) {
    const sc = wandering7({ seed: TRAIN_SEED + k }),
      x = inputs(sc),
      y = track(sc);
    for (let i = 0; i < D; i++) {
      for (let j = 0; j < D; j++) A[i * D + j]! += x[i]! * x[j]!;
      for (let o = 0; o < O; o++) R[i * O + o]! += x[i]! * y[o]!;
    }
  }
  const f = cholesky(A, D);
  if (!f) throw new Error("the training flights' normal equations are singular");
  const B = new Float64Array(D * O),
    r = new Float64Array(D);
  for (let o = 0; o < O; o++) {
    for (let i = 0; i < D; i++) r[i] = R[i * O + o]!;
    f.solve(r).forEach((v, i) => (B[i * O + o] = v));
  }
  return { B, D, O };
}

/** The predicted mapping of one flight: the track at S (linear between grid points), t along its left normal. */
function predicted(model: ReturnType<typeof train>, sc: Scenario): MapFn {
  const { B, D, O } = model,
    frame = frameOf(sc),
    x = inputs(sc),
    y = new Float64Array(O);
  for (let o = 0; o < O; o++) for (let i = 0; i < D; i++) y[o]! += x[i]! * B[i * O + o]!;
  return (S, t) => {
    const u = (S - GRID_FROM) / GRID_STEP,
      j = Math.min(grid.length - 2, Math.max(0, Math.floor(u))),
      f = u - j;
    const at = (c: number) => (1 - f) * y[3 * j + c]! + f * y[3 * j + 3 + c]!;
    const psi = at(2);
    return outOf(frame, at(0) - t * Math.sin(psi), at(1) + t * Math.cos(psi));
  };
}

/** The median, as wanderingFigures (scripts/targets.ts) takes it: the mean of the middle two of an even count. */
function median(x: readonly number[]): number {
  const s = [...x].sort((a, b) => a - b),
    h = s.length >> 1;
  return s.length % 2 ? s[h]! : 0.5 * (s[h - 1]! + s[h]!);
}

const [first, last] = (process.argv[2] ?? "7001-7200").split("-").map(Number) as [number, number];
const model = train(Number(process.argv[3] ?? 3000));
const rows: { seed: number; oracle: number; flightpath: number; ling1978: number }[] = [];
for (let seed = first; seed <= last; seed++) {
  const sc = wandering7({ seed });
  const fp = fitModel("flightpath", sc.controls),
    ling = ling1978Best(sc.controls);
  rows.push({
    seed,
    oracle: errorSums(predicted(model, sc), sc.targets, sc.truth).max,
    flightpath: errorSums((S, t) => fp.toMap(S, t), sc.targets, sc.truth).max,
    ling1978: errorSums((S, t) => ling.toMap(S, t), sc.targets, sc.truth).max,
  });
}
const worst = (k: "oracle" | "flightpath" | "ling1978") => Math.max(...rows.map((r) => r[k]));
const ratios = (k: "oracle" | "flightpath") => rows.map((r) => r[k] / r.ling1978);
console.log(
  `seeds ${first}-${last}, the predictor in the ${BY_TAKEOFF ? "map's frame (take-off known)" : "chord frame"}; ` +
    "max error over the seeds' targets (km) and its ratio to ling1978's:",
);
for (const k of ["oracle", "flightpath"] as const)
  console.log(
    `${k}: ${worst(k).toFixed(3)} km = ${(worst(k) / worst("ling1978")).toFixed(2)}; per seed median ${median(ratios(k)).toFixed(3)}, ` +
      `${ratios(k).filter((r) => r > 0.7).length} of ${rows.length} above 0.7, worst ${Math.max(...ratios(k)).toFixed(2)}`,
  );
console.log(`ling1978: ${worst("ling1978").toFixed(3)} km`);
