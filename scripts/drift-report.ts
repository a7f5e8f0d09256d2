/**
 * docs/accuracy.md's section "Drift between two passes" (npm run accuracy): the Chukchi two-pass
 * sample and seeded strip pairs, each leg measured from the two strips against the simulator's
 * truth (scripts/drift.ts).
 */
import {
  observationsOfStrip,
  pairCase,
  pairFigures,
  pooled,
  positionSS,
  sightingsOf,
  stripLegErrors,
  type DriftFigures,
  type PairCase,
  type PairFigures,
  type SampleStrip,
} from "./drift";
import { buildTwoPassSample } from "./two-pass-sample";

/**
 * Held-out pair seeds: nothing was chosen on them. The pair generator, the sample's second pass
 * and the diagnostics below were looked at on seeds 1-40 and 9001-9040.
 */
export const DRIFT_SEEDS = Array.from({ length: 40 }, (_, i) => 15001 + i);
/** The target: about sqrt(2) x the single strip's 0.25 km. */
export const LEG_TARGET_KM = 0.35;
/** Controls within the old line band of the first pass's line: five of the Chukchi landmarks. */
export const FULL_LINE = 5;

/** The sample's legs from its own file's contents (as a project holds them), and each strip's floe positions' RMS. */
export function sampleFigures(): DriftFigures & { readonly positionRms: readonly number[] } {
  const s = buildTwoPassSample();
  const passes = (s.sample.strips as SampleStrip[]).map(observationsOfStrip);
  const truth = s.tp.legs.map((l) => ({ floe: l.floe, dX: l.dX, dY: l.dY, dtHours: l.dtSeconds / 3600 }));
  const positionRms = s.tp.passes.map((p, i) =>
    Math.sqrt(positionSS(sightingsOf(passes[i]!), p.sightings) / p.sightings.length),
  );
  return { ...pooled(stripLegErrors(passes, truth)), positionRms };
}

/** The held-out pairs, as the section reports them: one map pick per landmark for both strips, or each strip its own. */
export interface DriftConditions {
  readonly shared: readonly PairCase[];
  readonly own: readonly PairCase[];
  /** flightpath held to a constant crab (so "auto" takes the arc path): a diagnostic. */
  readonly constantCrab: readonly PairCase[];
}

export function driftConditions(seeds: readonly number[]): DriftConditions {
  return {
    shared: seeds.map((s) => pairCase(s)),
    own: seeds.map((s) => pairCase(s, { sharedMapPicks: false })),
    constantCrab: seeds.map((s) => pairCase(s, {}, { crabModel: "constant" })),
  };
}

/** The pairs whose second strip has `n` controls within the old line band (scripts/drift.ts); n = 3 takes 3 or fewer. */
export const secondLine = (cases: readonly PairCase[], n: number) =>
  cases.filter((c) => (n <= 3 ? c.lineControls[1] <= n : c.lineControls[1] === n));

/** Markdown prose wrapped at this width, as the rest of docs/accuracy.md. */
const WIDTH = 100;

/** A paragraph (or a list item, "- " kept and the rest indented) as lines of at most WIDTH, by words. */
function wrap(text: string): string[] {
  const item = text.startsWith("- "),
    out: string[] = [];
  let line = "";
  for (const word of (item ? text.slice(2) : text).split(" ")) {
    const lead = out.length === 0 ? (item ? "- " : "") : item ? "  " : "";
    if (line && (lead + line + " " + word).length > WIDTH) {
      out.push(lead + line);
      line = word;
    } else line = line ? `${line} ${word}` : word;
  }
  out.push((out.length === 0 ? (item ? "- " : "") : item ? "  " : "") + line);
  return out;
}

const km = (x: number) => x.toFixed(3);
const row = (what: string, f: DriftFigures, positions: string, pairs?: number) =>
  `| ${what} | ${pairs ?? "-"} | ${f.legs} | ${km(f.rms)} / ${f.max.toFixed(2)} | ${f.speedRms.toFixed(3)} / ${f.speedMax.toFixed(2)} | ${f.rmsZ.toFixed(2)} | ${(100 * f.within95).toFixed(0)} % | ${positions} |`;
const pairRow = (what: string, f: PairFigures) =>
  row(what, f, `${km(f.positionRms[0])} / ${km(f.positionRms[1])}`, f.pairs);

/** The section's lines. */
export function driftSection(seeds: readonly number[] = DRIFT_SEEDS): string[] {
  const sample = sampleFigures(),
    c = driftConditions(seeds);
  const all = pairFigures(c.shared),
    own = pairFigures(c.own),
    constant = pairFigures(c.constantCrab);
  const byLine = [FULL_LINE, FULL_LINE - 1, 3].map((n) => ({ n, cases: secondLine(c.shared, n) }));
  const firstLine = c.shared.every((p) => p.lineControls[0] === FULL_LINE);
  const met = (f: DriftFigures) => (f.rms <= LEG_TARGET_KM ? "met" : "not met");
  return [
    "## Drift between two passes",
    "",
    ...wrap(
      `The Chukchi scene flown twice a day apart, the pack ice drifting with a known field (src/sim/two-pass.ts, docs/two-pass.md). Each strip is fitted on its own by flightpath (the default options), its floe sightings are projected, and src/tracks makes the tracks and legs; a sighting's time is read off its strip's time marks, its error estimate is the fit's leave-one-out errors interpolated in S (the targets table's rule), over sqrt(2) as the 1-sigma per coordinate (scripts/drift.ts). Controls: the scene's nine landmarks where each strip shows them, map picks with 0.07 km of noise per coordinate, one pick per landmark serving both strips unless said; strip picks and floe picks exact. Pairs: seeds ${seeds[0]}-${seeds[seeds.length - 1]}, held out (the generator, the sample's second pass and the diagnostics were looked at on seeds 1-40 and 9001-9040); each a plan about the Chukchi flight's (a 20-40 deg left turn, a 5-18 deg right one) flown twice, 20-30 h apart, each pass in its own 3-12 m/s wind, steered leg by leg onto the plan's track and off it by up to 1 km at take-off and 2 deg on a leg; the drift 4-12 km/day either way along the fast-ice edge, its shear over 2-8 km. \`tests/tracks/drift-accuracy.test.ts\` asserts these figures on the first 30 seeds, from the same functions.`,
    ),
    "",
    ...wrap(
      "Cells: the leg vector's error (measured minus true displacement) RMS / max in km; the speed's error RMS / max in km/day; RMS z, the leg error over sqrt(2) times its stated sigma (1 when the sigma is right); the share of legs within 2.45 sigma (95 % if right); the floe positions' RMS error on each strip alone, first / second.",
    ),
    "",
    "| case | pairs | legs | leg error RMS / max (km) | speed error RMS / max (km/day) | RMS z | within 2.45 sigma | positions RMS, first / second strip (km) |",
    "| --- | --- | --- | --- | --- | --- | --- | --- |",
    row(
      "the sample (its files as a project holds them)",
      sample,
      `${km(sample.positionRms[0]!)} / ${km(sample.positionRms[1]!)}`,
    ),
    pairRow("pairs", all),
    pairRow("pairs, each strip its own map picks", own),
    ...byLine
      .filter((b) => b.cases.length > 0)
      .map((b) =>
        pairRow(
          `pairs whose second strip has ${b.n <= 3 ? `${b.n} or fewer` : b.n} controls within the old line band${b.n === FULL_LINE ? " (as the first)" : ""}`,
          pairFigures(b.cases),
        ),
      ),
    pairRow('pairs, flightpath held to `crabModel: "constant"` (a diagnostic)', constant),
    "",
    ...wrap(
      `Target: leg RMS <= ${LEG_TARGET_KM} km. The sample: ${km(sample.rms)} km, ${met(sample)}. The pairs: ${km(all.rms)} km, ${met(all)} (worst pair ${all.worst.seed}, ${all.worst.rms.toFixed(2)} km).`,
    ),
    "",
    ...wrap(
      `Why. A leg's error is the difference of its two positions' errors (each strip's own map picks move the legs' RMS from ${km(all.rms)} to ${km(own.rms)} km), so the legs' RMS is about the root sum of squares of the two strips' position errors: the target holds only where each strip alone is near 0.25 km. Two changes to the per-strip fit brought them there, neither in the tracks' arithmetic (docs/flightpath-choices.md, "No line band" and "A steady wind on the arc path"):`,
    ),
    "",
    ...wrap(
      `- flightpath used to count a control as on the flight line (carrying a knot of its path) only within 0.025 of the controls' S span of it (2.6 km here). The scene is laid along the first pass, so ${firstLine ? "every" : "not every"} first strip has all ${FULL_LINE} near-line landmarks within that band; the second flies a km or two beside it, and in ${c.shared.length - byLine[0]!.cases.length} of ${c.shared.length} pairs some of them fall outside it (the rows above still group the pairs so): its path had fewer knots to follow the turns, and the second strips' positions erred 1.572 km RMS (1.045 km with 4 in the band, 1.748 with 3 or fewer). Now every control informs the path, none sorted by its distance from the line, and the second strips err ${km(all.positionRms[1])} km.`,
    ),
    ...wrap(
      `- These flights turn by 20-40 deg in a 3-12 m/s wind, so the crab turns with the track. "auto" estimated such a wind on the spline path only (the arc path took one crab angle), and the first strips erred 0.460 km RMS, 0.297 held to a constant crab on the arc path. The arc path now takes the wind's crab too: the first strips err ${km(all.positionRms[0])} km, and held to a constant crab ${km(constant.positionRms[0])}.`,
    ),
    "",
    ...wrap(
      `The stated sigmas: RMS z ${all.rmsZ.toFixed(2)} over the pairs and ${sample.rmsZ.toFixed(2)} on the sample (1 if right; each sigma is the fit's leave-one-out errors interpolated in S, and those at the end controls are extrapolations, with the range error of k and the crab in quadrature); ${(100 * (1 - all.within95)).toFixed(0)} % of the pairs' legs lie beyond 2.45 sigma (5 % if right). Each position's own sigma is about right (RMS z 0.86 over these pairs' positions, tests/geometry/position-error.test.ts); a leg's takes its two positions as independent, but one map pick of a landmark moves both strips' fits alike and cancels in the leg, so the legs' sigmas are on the safe side (with each strip its own map picks, RMS z ${own.rmsZ.toFixed(2)}).`,
    ),
    "",
  ];
}
