import { describe, expect, it } from "vitest";
import { type Control, FitError } from "../../../src/geometry";
import {
  compareMethods,
  type CompareMethod,
  ILL_CONDITIONED,
  TPS_ILL_CONDITIONED,
} from "../../../src/geometry/compare";
import { spread12 } from "../../fixtures/gdal";

const names = Object.keys(compareMethods) as CompareMethod[];
/** Fewest enabled controls each method accepts. */
const minimum: Record<CompareMethod, number> = {
  helmert: 2,
  affine: 3,
  polynomial1: 3,
  polynomial2: 6,
  polynomial3: 10,
  derenyi1974: 5,
  leberl1972: 5,
  tps: 3,
};

const thrown = (f: () => unknown): FitError => {
  try {
    f();
  } catch (e) {
    if (e instanceof FitError) return e;
    throw e;
  }
  throw new Error("expected a FitError");
};

/**
 * Controls on the line t = 0.5 S + 3 in the strip (a diagonal, to show the check is not
 * axis-bound), moved off it by up to `jitter` in a pattern that is not itself a few lines.
 */
const onLine = (n: number, jitter = 0): Control[] =>
  Array.from({ length: n }, (_, i) => {
    const S = 10 * i,
      t = 0.5 * S + 3 + jitter * Math.sin(2.3 * i);
    return { id: `L${i}`, S, t, X: 100 + 0.9 * S - 0.2 * t + 0.001 * S * S, Y: 200 + 0.3 * S + t };
  });

describe("refusal: too few controls", () => {
  it.each(names)("%s names itself, the count needed and the count given", (name) => {
    const few = spread12.controls.slice(0, minimum[name] - 1);
    const e = thrown(() => compareMethods[name](few));
    expect(e.message).toMatch(
      new RegExp(
        `^${name}: needs at least ${minimum[name]} enabled controls .*got ${few.length}: the system is singular$`,
      ),
    );
    // ... and the minimum itself is enough.
    expect(() => compareMethods[name](spread12.controls.slice(0, minimum[name]))).not.toThrow();
  });

  it("counts only enabled controls", () => {
    const cs = spread12.controls.slice(0, 3).map((c, i) => ({ ...c, enabled: i !== 1 }));
    expect(thrown(() => compareMethods.affine(cs)).message).toMatch(
      /^affine: needs at least 3 enabled controls .*got 2/,
    );
  });
});

describe("refusal: rank-deficient control sets", () => {
  it.each(["affine", "polynomial1", "polynomial2", "polynomial3", "tps"] as const)(
    "%s refuses controls on one (diagonal) line of the strip",
    (name) => {
      const e = thrown(() => compareMethods[name](onLine(12)));
      expect(e.message).toMatch(
        new RegExp(
          `^${name}: the system is singular \\(rank \\d+ of \\d+, condition .*\\): the controls lie on one line`,
        ),
      );
    },
  );

  it("polynomial3 refuses a 4 x 3 grid: three lines of t cannot fix the cubic in t", () => {
    const cs: Control[] = [];
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 3; j++)
        cs.push({ id: `${i}${j}`, S: 10 * i, t: 5 * j, X: 10 * i + j, Y: 5 * j + 0.1 * i * i });
    expect(thrown(() => compareMethods.polynomial3(cs)).message).toMatch(
      /^polynomial3: the system is singular \(rank 9 of 10/,
    );
    expect(() => compareMethods.polynomial2(cs)).not.toThrow();
  });

  it("derenyi1974 and leberl1972 refuse controls whose map positions lie on one line", () => {
    const cs = spread12.controls.slice(0, 6).map((c, i) => ({ ...c, X: 10 * i, Y: 5 * i + 1 }));
    for (const name of ["derenyi1974", "leberl1972"] as const) {
      expect(thrown(() => compareMethods[name](cs)).message).toMatch(
        new RegExp(`^${name}: the system is singular.*map positions`),
      );
    }
  });

  it("every method refuses controls that all share one strip point", () => {
    const cs = Array.from({ length: 12 }, (_, i) => ({ id: `p${i}`, S: 1, t: 2, X: i, Y: i * i }));
    for (const name of ["helmert", "affine", "polynomial1", "polynomial2", "polynomial3"] as const) {
      expect(thrown(() => compareMethods[name](cs)).message).toBe(
        `${name}: all enabled controls share one strip point (to rounding), so there is nothing to fit`,
      );
    }
    // tps names the first pair; eq. (7) needs two S.
    expect(thrown(() => compareMethods.tps(cs)).message).toMatch(
      /^tps: control p1 is at the same strip point as control p0/,
    );
    expect(thrown(() => compareMethods.derenyi1974(cs)).message).toMatch(/^derenyi1974: all controls share one S/);
  });

  it("derenyi1974 and leberl1972 refuse controls that all share one map point", () => {
    const cs = spread12.controls.map((c) => ({ ...c, X: 7, Y: 8 }));
    for (const name of ["derenyi1974", "leberl1972"] as const) {
      expect(thrown(() => compareMethods[name](cs)).message).toMatch(new RegExp(`^${name}: .*coincide on the map`));
    }
  });

  it("derenyi1974 and leberl1972 refuse an eq. (7) baseline of 1e-13 in the strip, not only an exact 0", () => {
    // Every control at S = 50 but one at 50 + 1e-13 with the first one's t: the first and last by S
    // are 1e-13 apart. Unrefused, k came out 4e14 and toMap(50, 0) at 1e42.
    const cs = spread12.controls.map((c, i) => ({
      ...c,
      S: i === 5 ? 50 + 1e-13 : 50,
      t: i === 5 ? spread12.controls[0]!.t : c.t,
    }));
    for (const name of ["derenyi1974", "leberl1972"] as const) {
      expect(thrown(() => compareMethods[name](cs)).message).toBe(
        `${name}: control G1 and control G6, the first and last by S, coincide in the strip (to rounding): eq. (7) has no baseline`,
      );
    }
  });

  it("derenyi1974 and leberl1972 refuse an eq. (7) pair 1e-13 apart on the map, not only at one point", () => {
    // G12 (last by S) moved to 1e-13 from G1 (first): unrefused, k came out 1e-15.
    const g1 = spread12.controls[0]!;
    const cs = spread12.controls.map((c, i) => (i === 11 ? { ...c, X: g1.X + 1e-13, Y: g1.Y } : c));
    for (const name of ["derenyi1974", "leberl1972"] as const) {
      expect(thrown(() => compareMethods[name](cs)).message).toBe(
        `${name}: control G1 and control G12 coincide on the map (to rounding): eq. (7) is singular`,
      );
    }
  });

  it("helmert and affine refuse a fit that flattens the strip (map positions on one line)", () => {
    const cs = spread12.controls.map((c) => ({ ...c, X: c.S + 2 * c.t, Y: 3 * (c.S + 2 * c.t) + 1 }));
    expect(thrown(() => compareMethods.affine(cs)).message).toMatch(
      /^affine: the fitted map flattens the strip onto a line/,
    );
    const same = spread12.controls.map((c) => ({ ...c, X: 5, Y: 6 }));
    expect(thrown(() => compareMethods.helmert(same)).message).toMatch(
      /^helmert: the fitted map flattens the strip onto a line or a point/,
    );
    for (const name of ["polynomial2", "polynomial3", "tps"] as const) {
      expect(thrown(() => compareMethods[name](cs)).message).toMatch(
        new RegExp(`^${name}: the least-squares affine .* has no inverse`),
      );
    }
  });

  it("tps refuses two controls at one strip point, naming both and pointing at the second", () => {
    const cs = [...spread12.controls, { ...spread12.controls[3]!, id: "dup", X: 0 }];
    const e = thrown(() => compareMethods.tps(cs));
    expect(e.message).toBe(
      "tps: control dup is at the same strip point as control G4: an interpolating spline cannot pass through both",
    );
    expect(e.index).toBe(12);
  });

  it("every method refuses a non-finite coordinate, naming the control", () => {
    const cs = spread12.controls.map((c, i) => (i === 4 ? { ...c, Y: NaN } : c));
    for (const name of names) {
      const e = thrown(() => compareMethods[name](cs));
      expect(e.message).toBe(`${name}: control G5: Y is not a finite number`);
      expect(e.index).toBe(4);
    }
  });
});

describe("ill-conditioning warnings", () => {
  // Jitter off a 110-long line (measured condition): affine 1e-2 (6.3e3), quadratic 0.1 (8.7e5),
  // cubic 1 (9.5e6), derenyi1974 / leberl1972 1e-2 (9.2e3). The cubic at 1e-2 is refused (below).
  it.each([
    ["affine", 1e-2],
    ["polynomial2", 0.1],
    ["polynomial3", 1],
    ["derenyi1974", 1e-2],
    ["leberl1972", 1e-2],
  ] as const)("%s warns, in a plain sentence, on controls within %s of one line", (name, jitter) => {
    const fit = compareMethods[name](onLine(12, jitter));
    expect(fit.diagnostics.condition).toBeGreaterThan(ILL_CONDITIONED);
    expect(fit.diagnostics.warnings).toEqual([
      expect.stringMatching(
        new RegExp(`^${name}: the fit is ill-conditioned \\(condition [0-9.e+]+ > 1\\.0e\\+3\\): .*controls`),
      ),
    ]);
  });

  it("a cubic 1e-2 off one line is refused, not just warned about: it is singular to double precision", () => {
    expect(thrown(() => compareMethods.polynomial3(onLine(12, 1e-2))).message).toMatch(
      /^polynomial3: the system is singular \(rank [0-9] of 10/,
    );
  });

  it("tps warns past its own threshold, not the least-squares one", () => {
    const spread = compareMethods.tps(spread12.controls);
    expect(spread.diagnostics.condition).toBeGreaterThan(100); // 195 measured: fine for a spline
    expect(spread.diagnostics.warnings).toEqual([]);
    const fit = compareMethods.tps(onLine(12, 1e-3)); // 1.7e9 measured
    expect(fit.diagnostics.condition).toBeGreaterThan(TPS_ILL_CONDITIONED);
    expect(fit.diagnostics.warnings[0]).toMatch(/^tps: the fit is ill-conditioned \(condition .* > 1\.0e\+8\)/);
  });

  it("the reported condition depends on the controls' shape, not the strip's orientation, position or units", () => {
    const c = Math.cos(0.7),
      s = Math.sin(0.7);
    const move = (cs: Control[]) =>
      cs.map((p) => ({ ...p, S: 1e4 + 3 * (c * p.S - s * p.t), t: -50 + 3 * (s * p.S + c * p.t) }));
    for (const name of ["helmert", "affine", "polynomial2", "polynomial3", "tps"] as const) {
      const cs = name === "polynomial3" ? onLine(12, 1) : onLine(12, 0.1);
      const base = compareMethods[name](cs).diagnostics.condition;
      expect(Math.abs(compareMethods[name](move(cs)).diagnostics.condition / base - 1)).toBeLessThan(1e-6);
    }
  });
});
