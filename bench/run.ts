/**
 * Throughput and fit cost, measured in one run (npm run bench). Seeded cases, so runs compare.
 * Targets (DESIGN.md): flightpath >= 0.25 x a plain affine loop, >= 3 x @allmaps/transform
 * helmert, >= 10 x its TPS; its inverse >= 10 M points/s on every path and crab; fitting 10,
 * 100, 1,000 controls; >= 20 M points/s projecting; the resampler >= 20 M output pixels/s (resample.ts). With --json, the last line is the headline
 * figures as JSON (medians): M points/s and fit ms.
 *
 * Every loop is warmed up (so it runs optimised), then timed in ROUNDS rounds that take each
 * loop in turn: a slow spell on the machine falls on all loops of a round, not on one loop.
 * Reported: the median (the figure to quote) and the best of the rounds, and for the ratio to the
 * affine loop also the median over rounds of each round's own ratio (paired: on a shared machine
 * a slow spell that falls on one round moves both of its times, so this is the steadier figure).
 * Then the command line's section (bench/cli.ts): spawned runs, wall time and peak memory.
 */
import { GeneralGcpTransformer } from "@allmaps/transform";
import {
  fitFlightpath,
  fitLing1978,
  loadInverse,
  type Control,
  type FlightpathDiagnostics,
  type Transform,
} from "../src/geometry";
import { realistic130km, seededRng, turnInWindOffLine } from "../src/sim";
import { resampleBench, resampleHeadline, resampleTable } from "./resample";
import { cliBench } from "./cli";

// The inverse is fetched on demand in the app; here from the start, as the command line has it.
await loadInverse();

// --cli-only: the command line's section alone (bench/cli.ts); --cli-10m adds its 10 M point case; --no-cli leaves it out.
if (process.argv.includes("--cli-only")) {
  await cliBench(process.argv.includes("--cli-10m"));
  process.exit(0);
}

const N = 1_000_000;
/** Points per inverse loop: random over the swath, as the forward's (the 200,000). */
const N_INVERSE = 200_000;
/** Timed rounds per throughput loop, after WARMUP untimed runs. */
const ROUNDS = 15;
const WARMUP = 3;
/** Time per fit size: fits run as often as fits in it (at most ROUNDS), so the bench stays near a minute. */
const FIT_BUDGET_MS = 5000;
/** Fits time their leave-one-out refits up to this many controls, and skip them beyond. */
const LOO_UP_TO = 100;
/** Fit sizes timed (leave-one-out up to LOO_UP_TO), and the sizes the JSON line reports. */
const FIT_SIZES = [10, 100, 1000, 10_000];
const json = process.argv.includes("--json");
const sc = realistic130km({ seed: 7, heading: 0.4, controlsOffLine: true, targets: 1 });
const rng = seededRng(2026, 9);
const S = new Float64Array(N),
  t = new Float64Array(N),
  X = new Float64Array(N),
  Y = new Float64Array(N);
const [s0, s1] = [Math.min(...sc.controls.map((c) => c.S)), Math.max(...sc.controls.map((c) => c.S))];
for (let i = 0; i < N; i++) {
  S[i] = rng.uniform(s0, s1);
  t[i] = rng.uniform(-25, 25);
}

const median = (xs: readonly number[]) => {
  const s = [...xs].sort((p, q) => p - q),
    h = s.length >> 1;
  return s.length % 2 ? s[h]! : 0.5 * (s[h - 1]! + s[h]!);
};
const time = (fn: () => void) => {
  const a = performance.now();
  fn();
  return performance.now() - a;
};

/**
 * Timings of a slow fn in ms, within about budgetMs: one warm-up run, then up to maxRuns timed
 * runs while they fit the budget. A run too slow for any after the warm-up is its own figure.
 */
function timeBoxed(fn: () => void, budgetMs: number, maxRuns: number): number[] {
  const first = time(fn),
    ms: number[] = [];
  for (let spent = first; ms.length < maxRuns && spent + (ms.at(-1) ?? first) <= budgetMs; spent += ms.at(-1)!)
    ms.push(time(fn));
  return ms.length > 0 ? ms : [first];
}

type Loop = { name: string; count: number; fn: () => void; ms: number[] };
const loops: Loop[] = [];
const loop = (name: string, fn: () => void, count = N) => loops.push({ name, count, fn, ms: [] });

const A = [1.1, 0.02, -0.03, 0.98, 5, -7];
loop("plain affine loop", () => {
  for (let i = 0; i < N; i++) {
    const s = S[i]!,
      u = t[i]!;
    X[i] = A[0]! * s + A[1]! * u + A[4]!;
    Y[i] = A[2]! * s + A[3]! * u + A[5]!;
  }
});
const fp = fitFlightpath(sc.controls);
const fpPath = fp.diagnostics.details.path;
loop(`flightpath toMapInto (default: ${fpPath} path)`, () => fp.toMapInto(S, t, X, Y));
const online = sc.controls.filter((c) => Math.abs(c.t) < 1);
const ling = fitLing1978(
  online.map((c) => ({
    ...c,
    X: c.X * Math.cos(0.4) + c.Y * Math.sin(0.4),
    Y: -c.X * Math.sin(0.4) + c.Y * Math.cos(0.4),
  })),
);
loop("ling1978 toMapInto", () => ling.toMapInto(S, t, X, Y));

const fpSpline = fitFlightpath(sc.controls, { path: "spline" });
loop("flightpath toMapInto (spline path)", () => fpSpline.toMapInto(S, t, X, Y));

const gcps = sc.controls.map((c) => ({
  source: [c.S, c.t] as [number, number],
  destination: [c.X, c.Y] as [number, number],
}));
const M = N;
for (const type of ["helmert", "thinPlateSpline"] as const) {
  const tr = new GeneralGcpTransformer(gcps, type);
  loop(
    `@allmaps/transform ${type} (per point)`,
    () => {
      for (let i = 0; i < M; i++) {
        const p = tr.transformForward([S[i]!, t[i]!]);
        X[i] = p[0];
      }
    },
    M,
  );
}

// The crab models' slower per-point paths, each over the same points moved into its own S range.
const over = (f: { range: readonly [number, number] }) =>
  Float64Array.from(S, (v) => f.range[0] + ((v - s0) / (s1 - s0)) * (f.range[1] - f.range[0]));
const windFit = fitFlightpath(turnInWindOffLine({ seed: 7, targets: 1 }).controls, { crabModel: "wind" });
const Swind = over(windFit);
loop(`flightpath toMapInto (${windFit.diagnostics.details.crabModel} crab, 90 deg turn)`, () =>
  windFit.toMapInto(Swind, t, X, Y),
);
const linearControls = realistic130km({
  seed: 7,
  heading: 0.4,
  controlsOffLine: true,
  crabDeg: 1,
  crabEndDeg: 6,
  targets: 1,
}).controls;
const linearFit = fitFlightpath(linearControls, { crabModel: "linear" });
const Slinear = over(linearFit);
loop(`flightpath toMapInto (${linearFit.diagnostics.details.crabModel} crab)`, () =>
  linearFit.toMapInto(Slinear, t, X, Y),
);
const linearSpline = fitFlightpath(linearControls, { crabModel: "linear", path: "spline" });

// The inverse of every path and crab, over random points of its swath (|t| <= 25) mapped forward.
const inverseOf = (name: string, f: Transform<FlightpathDiagnostics>) => {
  const Si = new Float64Array(N_INVERSE),
    ti = new Float64Array(N_INVERSE),
    Xi = new Float64Array(N_INVERSE),
    Yi = new Float64Array(N_INVERSE);
  for (let i = 0; i < N_INVERSE; i++) {
    Si[i] = f.range[0] + rng.uniform(0, 1) * (f.range[1] - f.range[0]);
    ti[i] = rng.uniform(-25, 25);
  }
  f.toMapInto(Si, ti, Xi, Yi);
  const details = f.diagnostics.details;
  loop(
    `flightpath toImageInto (${name}: ${details.path} path, ${details.crabModel} crab)`,
    () => f.toImageInto(Xi, Yi, Si, ti),
    N_INVERSE,
  );
};
inverseOf("default", fp);
inverseOf("spline", fpSpline);
inverseOf("wind, 90 deg turn", windFit);
inverseOf("linear crab", linearFit);
inverseOf("linear crab", linearSpline);

for (const l of loops) for (let w = 0; w < WARMUP; w++) l.fn();
for (let r = 0; r < ROUNDS; r++) for (const l of loops) l.ms.push(time(l.fn));

const fits: [number, number, number][] = [];
for (const n of FIT_SIZES) {
  const span = 10 * n;
  const controls: Control[] = Array.from({ length: n }, (_, i) => {
    const Sv = (span * (i + 0.5)) / n,
      tv = i % 3 === 0 ? 0 : i % 3 === 1 ? 15 : -15;
    return { id: `C${i}`, S: Sv, t: tv, X: Sv + (0.001 * Sv * Sv) / span - 0.05 * tv, Y: tv + 0.02 * Sv };
  });
  const ms = timeBoxed(() => fitFlightpath(controls, { skipLeaveOneOut: n > LOO_UP_TO }), FIT_BUDGET_MS, ROUNDS);
  fits.push([n, median(ms), Math.min(...ms)]);
}

const rates = loops.map((l) => ({ name: l.name, med: median(l.ms), best: Math.min(...l.ms), count: l.count }));
const perS = (count: number, ms: number) => count / (ms / 1000);
const [affine, flight, , , helmert, tps] = rates.map((r) => ({
  med: perS(r.count, r.med),
  best: perS(r.count, r.best),
}));
console.log(`${ROUNDS} rounds after ${WARMUP} warm-up runs; median (best)\n`);
console.log("| what | ms | points/s | vs affine loop | paired |\n| --- | --- | --- | --- | --- |");
rates.forEach((r, k) => {
  const med = perS(r.count, r.med),
    best = perS(r.count, r.best);
  // Each round's rate over that round's affine rate.
  const paired = median(loops[k]!.ms.map((ms, round) => perS(r.count, ms) / perS(N, loops[0]!.ms[round]!)));
  console.log(
    `| ${r.name} | ${r.med.toFixed(1)} (${r.best.toFixed(1)}) | ${(med / 1e6).toFixed(2)} M (${(best / 1e6).toFixed(2)} M) | ${(med / affine!.med).toFixed(3)} (${(best / affine!.best).toFixed(3)}) | ${paired.toFixed(3)} |`,
  );
});
const ratio = (p: number, q: number) => (p / q).toFixed(1);
console.log(
  `\nflightpath / allmaps helmert: ${ratio(flight!.med, helmert!.med)} x (${ratio(flight!.best, helmert!.best)} x);` +
    ` / allmaps TPS: ${ratio(flight!.med, tps!.med)} x (${ratio(flight!.best, tps!.best)} x)`,
);
console.log("\n| controls | fit (ms) |\n| --- | --- |");
for (const [n, med, best] of fits)
  console.log(`| ${n} | ${med.toFixed(1)} (${best.toFixed(1)})${n > LOO_UP_TO ? " (no leave-one-out)" : ""} |`);

const resample = await resampleBench();
console.log(resampleTable(resample));
const cli = process.argv.includes("--no-cli") ? undefined : await cliBench(process.argv.includes("--cli-10m"));

if (json) {
  // Medians, M points/s and ms, for scripts; the rows by the names they were given above.
  const mpts = (name: string) =>
    perS(rates.find((r) => r.name === name)!.count, rates.find((r) => r.name === name)!.med) / 1e6;
  const fitMs = Object.fromEntries(fits.map(([n, med]) => [String(n), med]));
  console.log(
    JSON.stringify({
      mpts_per_s: {
        affine: mpts("plain affine loop"),
        default: mpts(`flightpath toMapInto (default: ${fpPath} path)`),
        default_inverse: mpts(loops.find((l) => l.name.startsWith("flightpath toImageInto (default:"))!.name),
        ling1978: mpts("ling1978 toMapInto"),
        allmaps_helmert: mpts("@allmaps/transform helmert (per point)"),
        allmaps_tps: mpts("@allmaps/transform thinPlateSpline (per point)"),
      },
      fit_ms: fitMs,
      resample_mpx_per_s: resampleHeadline(resample),
      ...(cli ? { cli } : {}),
    }),
  );
}
