/**
 * Regenerates docs/accuracy.md: every model over a family of simulated cases, errors against the
 * simulator's exact truth, and flightpath's leave-one-out estimate beside its true error.
 * Run: npm run accuracy
 */
import { writeFileSync } from "node:fs";
import { MODELS, loadModels, type Control, type FitFunction, type ModelTransform } from "../src/geometry";
import {
  circle,
  parabola,
  realistic130km,
  sCurve,
  straight,
  turnInWind,
  turnInWindOffLine,
  uTurn,
  wandering7,
  type Scenario,
} from "../src/sim";
import {
  HEADINGS,
  crabFigures,
  errorSums,
  ling1978Best,
  nearLineFigures,
  offLineFigures,
  onLineFigures,
  perfectOf,
  type RatioFigures,
  wanderingFigures,
} from "./targets";
import { driftSection } from "./drift-report";

interface Case {
  name: string;
  controls: Control[];
  /** Targets as picked (with the case's picking noise), and at their exact strip positions. */
  targets: { S: number; t: number }[];
  exactTargets: { S: number; t: number }[];
  truth: { X: number; Y: number }[];
  /** The flight's own mapping, where there is one: a perfect model, fed the picks. */
  perfect?: (S: number, t: number) => { X: number; Y: number };
  /** The true k and crab (radians), where the crab is one steady angle over the targets' span. */
  truthOffsets?: { k: number; crab: number };
}

/** A crab that changes by less than this over the span counts as steady (degrees). */
const STEADY_CRAB_DEG = 0.5;

const fromScenario = (name: string, sc: Scenario): Case => ({
  name,
  controls: sc.controls,
  targets: sc.targets,
  exactTargets: sc.exact.targets,
  truth: sc.truth,
  perfect: perfectOf(sc),
  truthOffsets:
    sc.meta.crabDeg.max - sc.meta.crabDeg.min < STEADY_CRAB_DEG
      ? { k: 1, crab: (((sc.meta.crabDeg.max + sc.meta.crabDeg.min) / 2) * Math.PI) / 180 }
      : undefined,
});

function paperParabola(): Case {
  const p = parabola(0.1);
  const targets: { S: number; t: number }[] = [],
    truth: { X: number; Y: number }[] = [];
  for (let i = 1; i <= 10; i++)
    for (let j = 0; j <= 5; j++) {
      targets.push({ S: p.arcLength(i / 10), t: (2 * j) / 10 });
      truth.push(p.point(i / 10, (2 * j) / 10));
    }
  return { name: "paper's parabola (units)", controls: p.controls([0, 0.5, 1]), targets, exactTargets: targets, truth };
}

await loadModels();
const models: [string, FitFunction][] = Object.entries(MODELS).map(([n, f]) => [
  n,
  n === "ling1978" ? ling1978Best : f,
]);

interface Cell {
  rms: number;
  max: number;
  exactRms: number;
  exactMax: number;
  maxes: number[];
  loo?: number;
  failed?: string;
}

/** RMS and max distance from the truth over points mapped by `map`. */
function errorsOf(
  map: (S: number, t: number) => { X: number; Y: number },
  pts: readonly { S: number; t: number }[],
  truth: Case["truth"],
) {
  const e = errorSums(map, pts, truth);
  return { rms: Math.sqrt(e.ss / e.n), max: e.max };
}

function evaluate(fit: FitFunction, c: Case, options?: object): Cell {
  let f: ModelTransform;
  try {
    f = fit(c.controls, options);
  } catch (e) {
    return {
      rms: NaN,
      max: NaN,
      exactRms: NaN,
      exactMax: NaN,
      maxes: [],
      failed: e instanceof Error ? e.message : String(e),
    };
  }
  const map = (S: number, t: number) => f.toMap(S, t);
  const picked = errorsOf(map, c.targets, c.truth),
    exact = errorsOf(map, c.exactTargets, c.truth);
  const per = f.model === "flightpath" ? f.diagnostics.details.controls : undefined;
  const loo = per ? Math.sqrt(per.reduce((s, x) => s + x.leaveOneOut ** 2, 0) / per.length) : undefined;
  return { rms: picked.rms, max: picked.max, exactRms: exact.rms, exactMax: exact.max, maxes: [exact.max], loo };
}

/** Cells of several cases pooled: RMS over all their targets (equal counts), the largest max. */
function pool(rs: Cell[]): Cell {
  const q = (f: (r: Cell) => number) => Math.sqrt(rs.reduce((s, r) => s + f(r) ** 2, 0) / rs.length);
  return {
    rms: q((r) => r.rms),
    max: Math.max(...rs.map((r) => r.max)),
    exactRms: q((r) => r.exactRms),
    exactMax: Math.max(...rs.map((r) => r.exactMax)),
    maxes: rs.flatMap((r) => r.maxes),
    loo: rs[0]!.loo === undefined ? undefined : q((r) => r.loo ?? 0),
    failed: rs.find((r) => r.failed)?.failed,
  };
}

const SEEDS = [101, 102, 103, 104, 105];
const families: { name: string; cases: Case[] }[] = [
  { name: "paper's parabola (units, not km)", cases: [paperParabola()] },
  { name: "straight, exact", cases: SEEDS.map((s) => fromScenario("straight", straight({ seed: s }))) },
  { name: "circle (1 deg bank), exact", cases: SEEDS.map((s) => fromScenario("circle", circle({ seed: s }))) },
  { name: "S-curve, exact", cases: SEEDS.map((s) => fromScenario("sCurve", sCurve({ seed: s }))) },
  {
    name: "turn in wind, exact, controls on the line",
    cases: SEEDS.map((s) => fromScenario("turnInWind", turnInWind({ seed: s }))),
  },
  {
    name: "turn in wind, exact, 4 more off the line",
    cases: SEEDS.map((s) => fromScenario("turnInWindOffLine", turnInWindOffLine({ seed: s }))),
  },
  {
    name: "turn in wind, 0.1 km noise, 4 more off the line",
    cases: SEEDS.map((s) => fromScenario("turnInWindOffLine", turnInWindOffLine({ seed: s, noiseKm: 0.1 }))),
  },
  { name: "U-turn, exact", cases: SEEDS.map((s) => fromScenario("uTurn", uTurn({ seed: s }))) },
  {
    name: "wandering, 7 controls, exact",
    cases: SEEDS.map((s) => fromScenario("wandering7", wandering7({ seed: s }))),
  },
  {
    name: "130 km realistic, crab 1 -> 6 deg over the flight, 5 on + 4 off the line, heading east",
    cases: SEEDS.map((s) =>
      fromScenario("r", realistic130km({ seed: s, heading: 0, controlsOffLine: true, crabDeg: 1, crabEndDeg: 6 })),
    ),
  },
  ...HEADINGS.flatMap(([h, heading]) => [
    {
      name: `130 km realistic, on the line only, heading ${h}`,
      cases: SEEDS.map((s) => fromScenario("r", realistic130km({ seed: s, heading, controlsOffLine: false }))),
    },
    {
      name: `130 km realistic, 5 on + 4 off the line, heading ${h}`,
      cases: SEEDS.map((s) => fromScenario("r", realistic130km({ seed: s, heading, controlsOffLine: true }))),
    },
  ]),
];

/** Seeds of the wider check and of the targets: in no development measurement. */
const WIDE_SEEDS = Array.from({ length: 30 }, (_, i) => 5001 + i);
/** Development seeds: the model's latest choices (heading knots per interval) were measured on these. */
const DEV_SEEDS = Array.from({ length: 30 }, (_, i) => 9001 + i);

const fmt = (x: number) =>
  Number.isNaN(x)
    ? "fails"
    : x === 0
      ? "0"
      : x < 1e-6
        ? x.toExponential(0)
        : x < 0.01
          ? x.toExponential(1)
          : x.toFixed(2);
const pair = (rms: number, max: number) => (Number.isNaN(rms) ? "fails" : `${fmt(rms)} / ${fmt(max)}`);
/** The wider check's cells: RMS to the metre, where 0.25 km is a target. */
const pair3 = (rms: number, max: number) =>
  Number.isNaN(rms) ? "fails" : `${rms === 0 ? "0" : rms.toFixed(3)} / ${fmt(max)}`;
const lines: string[] = [
  "# Accuracy",
  "",
  "Regenerated by `npm run accuracy` (scripts/accuracy.ts); do not edit by hand. Every model over",
  "simulated cases from `src/sim` (exact truth from integrating the flight: beam square to the",
  "heading, film driven by ground speed). Cells: RMS / max error over the targets in km (the",
  "parabola in its own units), pooled over seeds " + SEEDS.join(", ") + ". Realistic cases: 130 km strip,",
  "controls 15-30 km apart, swath +-25 km, a 3.4 deg crab at take-off, 0.1 km picking noise on",
  "controls (strip and map) and targets. `ling1978` is given only the controls on the flight line",
  'and a frame turned so that the flight runs along +X, as the method requires. "fails": the',
  "model refused the controls (singular, or the method's own limits) in at least one seed.",
  "",
  "Two figures for flightpath. **End to end** (the model columns): the targets as picked, with the",
  "case's picking noise; this is what a user gets. **Exact targets**: the same fit, evaluated at the",
  "targets' exact strip positions; this is the model's own error, since no model can undo the noise",
  "of a target's pick. **Noise floor**: the flight's exact mapping fed the picked targets, the error",
  "every model has even with a perfect fit (0.1 km on S and t: about 0.14 km).",
  "",
];
// The design's accuracy targets first: the held-out seeds, from the functions the acceptance test asserts on.
const TAIL_SEEDS = Array.from({ length: 200 }, (_, i) => 8001 + i);
/** Seeds on which the wandering flight's tails were diagnosed (the tension prior was tried on them, not kept). */
const DIAGNOSED_SEEDS = Array.from({ length: 200 }, (_, i) => 7001 + i);
{
  const off = offLineFigures(WIDE_SEEDS),
    on = onLineFigures(WIDE_SEEDS),
    w = wanderingFigures(WIDE_SEEDS),
    tail = wanderingFigures(TAIL_SEEDS),
    seen = wanderingFigures(DIAGNOSED_SEEDS);
  const model = Math.sqrt(off.endToEnd ** 2 - off.floor ** 2);
  const seedRange = (xs: readonly number[]) => `${xs[0]}-${xs[xs.length - 1]}`;
  lines.push(
    "## The targets",
    "",
    `The design's accuracy targets on the held-out seeds ${seedRange(WIDE_SEEDS)} (no development choice was measured on them), realistic strips at`,
    "each of three headings (east, north, 225 deg); `tests/geometry/flightpath-targets.test.ts` asserts the same figures",
    "from the same functions (scripts/targets.ts).",
    "",
    "| target | measured | met |",
    "| --- | --- | --- |",
    `| 5 on + 4 off the line: RMS <= 0.25 km | ${off.exact.toFixed(3)} km at the targets' exact strip positions (the model's own error); ${off.endToEnd.toFixed(3)} km at the targets as picked, whose own picking noise adds ${off.floor.toFixed(3)} km that no model removes (sqrt(${off.endToEnd.toFixed(3)}^2 - ${off.floor.toFixed(3)}^2) = ${model.toFixed(3)}). ling1978 ${off.ling1978.toFixed(3)}, TPS ${off.tps.toFixed(3)} as picked | ${off.exact <= 0.25 ? "yes, as the model's error" : "no"}; ${off.endToEnd <= 0.25 ? "and as picked" : "not as picked"} |`,
    `| on the line only: RMS within 1.05 x ling1978's | ${on.map((h) => `${h.heading} ${h.ratio.toFixed(3)}`).join(", ")} (${on.map((h) => h.flightpath.toFixed(3)).join(", ")} km); one seed's ratio at most ${Math.max(...on.map((h) => h.worstSeed)).toFixed(2)} | ${on.every((h) => h.ratio <= 1.05) ? "yes" : "no"}, pooled over the seeds |`,
    `| wandering, 7 exact controls: max error <= 0.7 x ling1978's | ${w.flightpathMax.toFixed(3)} / ${w.ling1978Max.toFixed(3)} km = ${w.ratio.toFixed(2)}; per seed median ${w.medianSeedRatio.toFixed(2)}, ${w.seedsAbove} of ${w.seeds} above 0.7 (worst ${w.worstSeedRatio.toFixed(2)}, seed ${w.worstSeed}) | ${w.ratio <= 0.7 ? "yes" : "no"}, over the seeds' targets |`,
    ...(
      [
        ["200 more seeds", TAIL_SEEDS, tail],
        ["the 200 seeds the tails were diagnosed on", DIAGNOSED_SEEDS, seen],
      ] as const
    ).map(
      ([what, seeds, f]) =>
        `| the same, ${what} (${seedRange(seeds)}) | ${f.flightpathMax.toFixed(3)} / ${f.ling1978Max.toFixed(3)} km = ${f.ratio.toFixed(2)}; per seed median ${f.medianSeedRatio.toFixed(2)}, ${f.seedsAbove} of ${f.seeds} above 0.7 (worst ${f.worstSeedRatio.toFixed(2)}, seed ${f.worstSeed}) | ${f.ratio <= 0.7 ? "yes" : "no"} |`,
    ),
    "",
    "Where flightpath's error is largest on the wandering flight it lies at the strip's ends: within the last",
    "control interval, where the heading is held only by the chord to the end control and the roughness prior.",
    "That prior carries the heading's trend through the last interval, where the wander may turn back: the",
    "best linear predictor of the track from the same seven controls in their chord frame, fitted to 3,000",
    "other flights of this simulator (scripts/wander-oracle.ts: it knows the wander's periods and size), errs",
    "0.381 km at most on 7001-7200 (0.34 x ling1978's), but its per seed median is 0.24 against flightpath's",
    "0.14, and 17 seeds exceed 0.7 against 5. Priors that hold the heading's curvature at the ends (a first-",
    "derivative term, the run-out's own roughness, a pull to the mean heading, a Matérn-like prior) trade the",
    'median seed for the tails, so they were not kept (docs/flightpath-choices.md, "The heading prior at the',
    'ends").',
    "",
  );
  process.stderr.write(".");
}
// The near-line aims: controls all on the line with ordinary picking noise, on seeds of their own.
/** Seeds of the near-line strips: in no development measurement (those were 1-200). */
const NEAR_LINE_SEEDS = Array.from({ length: 100 }, (_, i) => 11001 + i);
{
  const near = nearLineFigures(NEAR_LINE_SEEDS),
    crab = crabFigures(NEAR_LINE_SEEDS);
  const row = (what: string, f: RatioFigures) =>
    `| ${what} | ${f.strips} | ${f.flightpath.toFixed(3)} | ${f.ling1978.toFixed(3)} | ${f.ratio.toFixed(3)} | ${f.mean.toFixed(3)} | ${f.p95.toFixed(2)} | ${f.worst.toFixed(2)} (seed ${f.worstSeed}) |`;
  const met = (f: RatioFigures) =>
    [f.ratio <= 0.9, f.p95 <= 1.1, f.worst <= 1.3].map((ok) => (ok ? "yes" : "no")).join(" / ");
  lines.push(
    "## Controls on the line with picking noise",
    "",
    `Controls on the flight line (\`nearLine130km\`) on seeds ${NEAR_LINE_SEEDS[0]}-${NEAR_LINE_SEEDS[NEAR_LINE_SEEDS.length - 1]} (no development choice was measured on them; those`,
    "were seeds 1-200), flown at the three headings in turn: the 130 km strip with its heading wandering +-3 deg,",
    "5-9 controls on the flight line from near one end to the other, picking noise 0.05 km on S and t and 0.1 km",
    "on X and Y, 40 exact targets 5-25 km off the line. RMS error at the targets (km), pooled over the strips,",
    "and flightpath's over ling1978's: pooled, and per strip its mean, 95th percentile and largest. The aims:",
    "pooled <= 0.9, 95th percentile <= 1.1, largest <= 1.3. `tests/geometry/flightpath-targets.test.ts`",
    "asserts on the first 30 of these seeds, from the same function (scripts/targets.ts).",
    "",
    "| strips | count | flightpath | ling1978 | ratio, pooled | per strip: mean | 95th percentile | largest |",
    "| --- | --- | --- | --- | --- | --- | --- | --- |",
    row("still air", near.still),
    row("a steady wind, 3-12 m/s from any direction", near.wind),
    row("still air, the controls' t set to exactly 0", near.exactLine),
    row("the wind: the exact track with the beam square to it, over ling1978", near.windTrack),
    "",
    `Met (pooled / 95th percentile / largest): still air ${met(near.still)}; in the wind ${met(near.wind)};`,
    `still air with the controls' t exact ${met(near.exactLine)}.`,
    "",
    "In the wind the aircraft crabs, and a target at range t is displaced along track by about t tan(crab):",
    "controls on the line cannot show it, and neither model sees it. The last row is a model that knows the",
    `flight's track exactly and only not the crab: its pooled ratio ${near.windTrack.ratio.toFixed(3)} is the best any model fed these`,
    "controls can do, and on some strips ling1978's path errors happen to cancel part of the crab's. That the",
    "controls cannot show it, measured: flightpath (the arc path, k = 1) given a crab, on the same strips in the",
    "wind. The controls fit as well at any crab; the targets do not, and with the flight's own crab (at",
    "mid-strip) the aims would be met many times over:",
    "",
    `| crab given | ${crab.crabDeg.map((d) => (Number.isNaN(d) ? "the flight's own" : `${d} deg`)).join(" | ")} |`,
    `| --- | ${crab.crabDeg.map(() => "---").join(" | ")} |`,
    `| controls: RMS miss (km) | ${crab.controls.map((x) => x.toFixed(4)).join(" | ")} |`,
    `| targets: RMS error (km) | ${crab.targets.map((x) => x.toFixed(3)).join(" | ")} |`,
    `| over ling1978's (${crab.ling1978.toFixed(3)} km) | ${crab.targets.map((x) => (x / crab.ling1978).toFixed(3)).join(" | ")} |`,
    "",
    "So the crab has to come from elsewhere: a flight log's drift angle, typed in the page's \"crab from the",
    'log" or given as `--crab`. The default model so (its path, k and the rest its own), on the same strips:',
    `given the flight's own crab ${crab.logged.own.toFixed(3)} km, ${(crab.logged.own / crab.ling1978).toFixed(3)} of ling1978's; that crab 1 degree off`,
    `${crab.logged.offByOne.toFixed(3)} km, ${(crab.logged.offByOne / crab.ling1978).toFixed(3)} of ling1978's (tests/geometry/given-crab.test.ts).`,
    "",
    "The controls' own t: every control here lies exactly on the flight line, and its picked t is noise.",
    "ling1978 takes all its controls on one line (their mean t), which here is exactly right; flightpath",
    "takes each control at its picked t, as it must where controls near the line are not exactly on it. The",
    "third row removes that difference. How the rules were chosen: docs/flightpath-choices.md.",
    "",
    "## Every model",
    "",
  );
  process.stderr.write(".");
}
const names = models.map(([n]) => n);
lines.push(
  `| case | ${names.join(" | ")} | flightpath, exact targets | noise floor | flightpath LOO RMS |`,
  `| --- | ${names.map(() => "---").join(" | ")} | --- | --- | --- |`,
);
const floorOf = (cases: Case[]) => {
  if (cases.some((c) => !c.perfect)) return NaN;
  return Math.sqrt(cases.reduce((s, c) => s + errorsOf(c.perfect!, c.targets, c.truth).rms ** 2, 0) / cases.length);
};
for (const fam of families) {
  const cells = models.map(([, fit]) => pool(fam.cases.map((c) => evaluate(fit, c))));
  const fp = cells[0]!;
  const floor = floorOf(fam.cases);
  lines.push(
    `| ${fam.name} | ${cells.map((c) => (c.failed ? "fails" : pair(c.rms, c.max))).join(" | ")} | ${pair(fp.exactRms, fp.exactMax)} | ${Number.isNaN(floor) ? "-" : fmt(floor)} | ${fmt(fp.loo ?? NaN)} |`,
  );
  process.stderr.write(".");
}
lines.push(
  "",
  "The last column is flightpath's own accuracy figure: the RMS over the controls of the distance",
  "by which each is missed when it is left out of the fit. It is an estimate a user has without truth;",
  "compare it with the true RMS in the flightpath column.",
  "",
);

// The wider check: the realistic strips and the wandering flight over 30 further seeds.
const fitOf = (name: string) => models.find(([n]) => n === name)![1];
const wideFamilies = (seeds: readonly number[]): { name: string; cases: Case[] }[] => [
  ...[false, true].map((off) => ({
    name: off ? "130 km realistic, 5 on + 4 off the line" : "130 km realistic, on the line only",
    cases: seeds.flatMap((s) =>
      HEADINGS.map(([, heading]) => fromScenario("r", realistic130km({ seed: s, heading, controlsOffLine: off }))),
    ),
  })),
  {
    name: "130 km realistic, crab 1 -> 6 deg, 5 on + 4 off the line",
    cases: seeds.flatMap((s) =>
      HEADINGS.map(([, heading]) =>
        fromScenario("r", realistic130km({ seed: s, heading, controlsOffLine: true, crabDeg: 1, crabEndDeg: 6 })),
      ),
    ),
  },
  {
    name: "wandering, 7 controls, exact",
    cases: seeds.map((s) => fromScenario("wandering7", wandering7({ seed: s }))),
  },
];
lines.push(
  "## Wider check",
  "",
  `Seeds ${WIDE_SEEDS[0]}-${WIDE_SEEDS[WIDE_SEEDS.length - 1]} (in no development measurement; the targets above, and their test, are measured on them), and the report's own`,
  `seeds ${SEEDS.join(", ")} again, and the development seeds ${DEV_SEEDS[0]}-${DEV_SEEDS[DEV_SEEDS.length - 1]} (on which the latest choices`,
  "were measured: not evidence, shown so that the gap between them and the held-out seeds can be seen);",
  "the realistic strips at each of the three headings pooled. Cells: RMS / max in km.",
  '"spline path": flightpath held to its spline path',
  '(`path: "spline"`, the default before the arc path\'s roughness was chosen by restricted',
  'likelihood), crab as "auto" chooses it; with a knot at every control it errs more on the 5 + 4 strip than with',
  'knots at the line controls only (docs/flightpath-choices.md, "No line band"). "worst max ratio": the largest per-seed ratio of flightpath\'s max error to',
  "ling1978's, exact targets.",
  "",
  "\"true k and crab\": flightpath's arc path given the simulator's k and (steady) crab instead of estimating them, exact",
  "targets: what the path alone costs. To meet 0.25 km end to end with the 0.14 km floor, the",
  "model's own error (exact targets) must be at most sqrt(0.25^2 - 0.14^2) = 0.21 km.",
  "",
  "| seeds | case | flightpath end to end | flightpath exact targets | spline path, exact targets | true k and crab, exact targets | ling1978 end to end | ling1978 exact targets | tps end to end | noise floor | RMS ratio to ling1978 (end to end) | worst max ratio |",
  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
);
/** The held-out 5 + 4 strip's figures, for the note under the table. */
let heldOut: { e2e: number; exact: number; given: number; floor: number } | undefined;
for (const [label, fam] of [WIDE_SEEDS, SEEDS, DEV_SEEDS].flatMap((seeds) =>
  wideFamilies(seeds).map((f) => [`${seeds[0]}-${seeds[seeds.length - 1]}`, f] as const),
)) {
  const fpCells = fam.cases.map((c) => evaluate(fitOf("flightpath"), c));
  const lingCells = fam.cases.map((c) => evaluate(fitOf("ling1978"), c));
  const fp = pool(fpCells),
    ling = pool(lingCells);
  const spline = pool(
    fam.cases.map((c) => evaluate(fitOf("flightpath"), c, { path: "spline", skipLeaveOneOut: true })),
  );
  const tps = pool(fam.cases.map((c) => evaluate(fitOf("tps"), c)));
  const given = fam.cases.every((c) => c.truthOffsets)
    ? pool(
        fam.cases.map((c) =>
          evaluate(fitOf("flightpath"), c, { ...c.truthOffsets, path: "arc", skipLeaveOneOut: true }),
        ),
      )
    : undefined;
  const worst = Math.max(...fpCells.map((c, i) => c.exactMax / lingCells[i]!.exactMax));
  const floor = floorOf(fam.cases);
  if (label.startsWith(String(WIDE_SEEDS[0])) && fam.name === "130 km realistic, 5 on + 4 off the line" && given) {
    heldOut = { e2e: fp.rms, exact: fp.exactRms, given: given.exactRms, floor };
  }
  lines.push(
    `| ${label} | ${fam.name} | ${pair3(fp.rms, fp.max)} | ${pair3(fp.exactRms, fp.exactMax)} | ${pair3(spline.exactRms, spline.exactMax)} | ${given ? pair3(given.exactRms, given.exactMax) : "-"} | ${pair3(ling.rms, ling.max)} | ${pair3(ling.exactRms, ling.exactMax)} | ${tps.failed ? "fails" : pair3(tps.rms, tps.max)} | ${fmt(floor)} | ${(fp.rms / ling.rms).toFixed(3)} | ${worst.toFixed(2)} |`,
  );
  process.stderr.write(".");
}
if (heldOut) {
  const need = Math.sqrt(Math.max(0.25 ** 2 - heldOut.floor ** 2, 0));
  lines.push(
    "",
    `Why the 5 + 4 strip misses 0.25 km end to end on the held-out seeds (${heldOut.e2e.toFixed(3)} km): the targets' own picking`,
    `noise is ${heldOut.floor.toFixed(2)} km, so the model's own error may be at most ${need.toFixed(3)} km, and it is ${heldOut.exact.toFixed(3)}. Given the true`,
    `k and crab the same path model gets ${heldOut.given.toFixed(3)} km: most of the gap is the estimate of k and the crab from four`,
    "controls 15 km off the line, each with 0.1 km of noise on all four coordinates (on development seeds: k within",
    "0.7 % and the crab within 0.3 deg RMS, which at 25 km range is 0.17 km across and 0.13 km along track).",
  );
}
lines.push("");
lines.push(...driftSection());
process.stderr.write(".");
writeFileSync(new URL("../docs/accuracy.md", import.meta.url), lines.join("\n"));
process.stderr.write(" docs/accuracy.md written\n");
