/**
 * Throughput and fit cost, measured in one run (npm run bench). Seeded cases, so runs compare.
 * Targets (DESIGN.md): flightpath >= 0.25 x a plain affine loop, >= 3 x @allmaps/transform
 * helmert, >= 10 x its TPS; fitting 10, 100, 1,000 controls; >= 20 M points/s projecting.
 */
import { GeneralGcpTransformer } from "@allmaps/transform";
import { fitFlightpath, fitLing1978, type Control } from "../src/geometry";
import { realistic130km, seededRng } from "../src/sim";

const N = 1_000_000;
const sc = realistic130km({ seed: 7, heading: 0.4, controlsOffLine: true, targets: 1 });
const rng = seededRng(2026, 9);
const S = new Float64Array(N), t = new Float64Array(N), X = new Float64Array(N), Y = new Float64Array(N);
const [s0, s1] = [Math.min(...sc.controls.map((c) => c.S)), Math.max(...sc.controls.map((c) => c.S))];
for (let i = 0; i < N; i++) {
  S[i] = rng.uniform(s0, s1);
  t[i] = rng.uniform(-25, 25);
}

/** Best of `runs` wall-clock timings of fn, in ms. */
function best(fn: () => void, runs = 5): number {
  let b = Infinity;
  for (let r = 0; r < runs; r++) {
    const a = performance.now();
    fn();
    b = Math.min(b, performance.now() - a);
  }
  return b;
}

const rows: [string, number, number][] = [];
const rate = (name: string, ms: number, count = N) => rows.push([name, ms, count / (ms / 1000)]);

const A = [1.1, 0.02, -0.03, 0.98, 5, -7];
rate("plain affine loop", best(() => {
  for (let i = 0; i < N; i++) {
    const s = S[i]!, u = t[i]!;
    X[i] = A[0]! * s + A[1]! * u + A[4]!;
    Y[i] = A[2]! * s + A[3]! * u + A[5]!;
  }
}));
const fp = fitFlightpath(sc.controls);
rate("flightpath toMapInto", best(() => fp.toMapInto(S, t, X, Y)));
const online = sc.controls.filter((c) => Math.abs(c.t) < 1);
const ling = fitLing1978(online.map((c) => ({ ...c, X: c.X * Math.cos(0.4) + c.Y * Math.sin(0.4), Y: -c.X * Math.sin(0.4) + c.Y * Math.cos(0.4) })));
rate("ling1978 toMapInto", best(() => ling.toMapInto(S, t, X, Y)));

const gcps = sc.controls.map((c) => ({ source: [c.S, c.t] as [number, number], destination: [c.X, c.Y] as [number, number] }));
const M = 100_000;
for (const type of ["helmert", "thinPlateSpline"] as const) {
  const tr = new GeneralGcpTransformer(gcps, type);
  tr.transformForward([S[0]!, t[0]!]);
  rate(`@allmaps/transform ${type} (per point)`, best(() => {
    for (let i = 0; i < M; i++) {
      const p = tr.transformForward([S[i]!, t[i]!]);
      X[i] = p[0];
    }
  }, 3), M);
}

const fits: [number, number][] = [];
for (const n of [10, 100, 1000]) {
  const span = 10 * n;
  const controls: Control[] = Array.from({ length: n }, (_, i) => {
    const Sv = (span * (i + 0.5)) / n, tv = i % 3 === 0 ? 0 : i % 3 === 1 ? 15 : -15;
    return { id: `C${i}`, S: Sv, t: tv, X: Sv + 0.001 * Sv * Sv / span - 0.05 * tv, Y: tv + 0.02 * Sv };
  });
  fits.push([n, best(() => fitFlightpath(controls, { skipLeaveOneOut: n > 100 }), n >= 1000 ? 1 : 3)]);
}

const affine = rows[0]![2];
console.log("| what | ms | points/s | vs affine loop |\n| --- | --- | --- | --- |");
for (const [name, ms, r] of rows) console.log(`| ${name} | ${ms.toFixed(1)} | ${(r / 1e6).toFixed(2)} M | ${(r / affine).toFixed(3)} |`);
const fpRate = rows[1]![2];
console.log(`\nflightpath / allmaps helmert: ${(fpRate / rows[3]![2]).toFixed(1)} x; / allmaps TPS: ${(fpRate / rows[4]![2]).toFixed(1)} x`);
console.log("\n| controls | fit (ms) |\n| --- | --- |");
for (const [n, ms] of fits) console.log(`| ${n} | ${ms.toFixed(1)}${n > 100 ? " (no leave-one-out)" : ""} |`);
