import fc from "fast-check";
import type { Control } from "../../src/geometry";

/** A smooth flight for property tests: heading theta0 + A sin(w S + phi), integrated on a fine step. */
export interface SmoothFlight {
  theta0: number;
  amp: number;
  omega: number;
  phi: number;
  /** S of the controls, increasing. */
  nodes: number[];
  /** t of the control line. */
  tLine: number;
}

const STEP = 0.25;

/** Map position of the path at S (t = 0), by midpoint integration of the heading. */
export function pathAt(f: SmoothFlight, S: number): [number, number, number] {
  let x = 0,
    y = 0;
  const n = Math.max(1, Math.ceil(Math.abs(S) / STEP));
  const h = S / n;
  for (let i = 0; i < n; i++) {
    const th = f.theta0 + f.amp * Math.sin(f.omega * (i + 0.5) * h + f.phi);
    x += h * Math.cos(th);
    y += h * Math.sin(th);
  }
  return [x, y, f.theta0 + f.amp * Math.sin(f.omega * S + f.phi)];
}

/** Controls on the control line t = tLine of a flight. */
export function flightControls(f: SmoothFlight): Control[] {
  return f.nodes.map((S, i) => {
    const [x, y, th] = pathAt(f, S);
    return { id: `C${i}`, S, t: f.tLine, X: x - f.tLine * Math.sin(th), Y: y + f.tLine * Math.cos(th) };
  });
}

/** Random smooth flights heading roughly east (map x increasing), 3 to 8 controls 10-30 apart. */
export const smoothFlight = (): fc.Arbitrary<SmoothFlight> =>
  fc
    .record({
      theta0: fc.double({ min: -0.4, max: 0.4, noNaN: true }),
      amp: fc.double({ min: 0, max: 0.15, noNaN: true }),
      omega: fc.double({ min: 0.005, max: 0.05, noNaN: true }),
      phi: fc.double({ min: 0, max: 6.28, noNaN: true }),
      gaps: fc.array(fc.double({ min: 10, max: 30, noNaN: true }), { minLength: 2, maxLength: 7 }),
      start: fc.double({ min: -50, max: 50, noNaN: true }),
      tLine: fc.double({ min: -5, max: 5, noNaN: true }),
    })
    .map(({ gaps, start, ...rest }) => {
      const nodes = [start];
      for (const g of gaps) nodes.push(nodes[nodes.length - 1]! + g);
      return { ...rest, nodes };
    });
