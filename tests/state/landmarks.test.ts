// Landmarks: a pick on one strip near another strip's control is offered that control's map position.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { fitModel, type FlightpathDetails } from "../../src/geometry";
import {
  addStrip,
  chooseStrip,
  derive,
  landmarksForPick,
  landmarksNear,
  readProject,
  type Project,
  type Strip,
} from "../../src/state";
import { chukchiGeographic } from "../cli/chukchi-globe";

const chukchi = readProject(
  readFileSync(new URL("../../public/samples/chukchi/project.json", import.meta.url), "utf8"),
);

/**
 * A second strip of the same flight, its film 40 px further along and with controls C1..C4 only:
 * the sample's controls come from the simulator, so C5's map position is the place's truth.
 */
function secondPass(p: Project, keep: (id: string) => boolean): Project {
  const second: Strip = {
    model: "flightpath",
    strip: { ...p.strip, id: "B" },
    controls: p.controls
      .filter((c) => keep(c.id))
      .map((c) => ({ ...c, strip: [c.strip[0] + 40, c.strip[1]] as const })),
    targets: [],
  };
  return addStrip(second)(p);
}
const fitOf = (p: Project) => fitModel(p.model, derive(p).controls, p.k === undefined ? {} : { k: p.k });

describe("landmarks", () => {
  it("a pick on the second strip where the first has a control is offered that control's map position, exactly", () => {
    const p = secondPass(chukchi, (id) => id !== "C5");
    const c5 = chukchi.controls.find((c) => c.id === "C5")!;
    const offers = landmarksForPick(p, [c5.strip[0] + 40, c5.strip[1]], fitOf(p));
    expect(offers[0]!.map).toBe(c5.map);
    expect(offers[0]!.from).toEqual([{ strip: "S1", control: "C5" }]);
    // The distance is the fit's error at C5 without C5: B is the first strip's flight without C5, so
    // the first strip fitted without C5 misses C5 by as much (0.20 km). The first strip's own leave-one-out
    // error there (0.22 km) holds the full fit's choices (its roughness weights), so it differs a little.
    const without = { ...chukchi, controls: chukchi.controls.filter((c) => c.id !== "C5") };
    const d = derive(chukchi).controls.find((c) => c.id === "C5")!;
    const q = fitOf(without).toMap(d.S, d.t);
    expect(offers[0]!.distanceKm).toBeCloseTo(Math.hypot(q.X - d.X, q.Y - d.Y), 6);
    const loo = (fitOf(chukchi).diagnostics.details as FlightpathDetails).controls.find((c) => c.id === "C5")!;
    expect(Math.abs(offers[0]!.distanceKm - loo.leaveOneOut)).toBeLessThan(0.05);
    expect(offers[0]!.distanceKm).toBeLessThan(1);
    // On the first strip, which has C5 (and every control B has): nothing to offer.
    const first = chooseStrip("S1")(p);
    expect(landmarksForPick(first, c5.strip, fitOf(first))).toEqual([]);
  });

  it("offers nothing far from every landmark, nor a place the current strip has as a control already", () => {
    const p = secondPass(chukchi, (id) => id !== "C5");
    const far = chukchi.targets[0]!;
    const offered = landmarksForPick(p, [far.strip[0] + 40, far.strip[1]], fitOf(p));
    for (const l of offered) expect(l.distanceKm).toBeLessThanOrEqual(3);
    // C1 is on both strips: picking near it on B offers nothing (B has it), C5 (only on S1) is offered.
    const c1 = chukchi.controls.find((c) => c.id === "C1")!;
    expect(landmarksNear(p, c1.map)).toEqual([]);
    const c5 = chukchi.controls.find((c) => c.id === "C5")!;
    expect(landmarksNear(p, [c5.map[0] + 0.6, c5.map[1] + 0.8])).toEqual([
      { map: c5.map, from: [{ strip: "S1", control: "C5" }], distanceKm: expect.closeTo(1, 12) },
    ]);
    expect(landmarksNear(p, [c5.map[0] + 3, c5.map[1] + 3])).toEqual([]);
    expect(landmarksNear(p, [c5.map[0] + 3, c5.map[1] + 3], 5)).toHaveLength(1);
  });

  it("a place several strips share is one landmark naming them all; disabled controls are not offered", () => {
    const c5 = chukchi.controls.find((c) => c.id === "C5")!;
    const third = addStrip({
      model: "flightpath",
      strip: { ...chukchi.strip, id: "C" },
      controls: [{ ...c5, id: "coast" }],
      targets: [],
    });
    const p = chooseStrip("B")(third(secondPass(chukchi, (id) => id !== "C5")));
    expect(landmarksNear(p, c5.map).map((l) => l.from)).toEqual([
      [
        { strip: "S1", control: "C5" },
        { strip: "C", control: "coast" },
      ],
    ]);
    const off = {
      ...p,
      others: {
        ...p.others!,
        before: [{ ...p.others!.before[0]!, controls: chukchi.controls.map((c) => ({ ...c, enabled: false })) }],
      },
    };
    expect(landmarksNear(off, c5.map).map((l) => l.from)).toEqual([[{ strip: "C", control: "coast" }]]);
  });

  it("on a geographic map: the distance in km of the projected plane, the position offered in lon/lat as typed", () => {
    const p = secondPass(chukchiGeographic, (id) => id !== "C5");
    const c5 = chukchiGeographic.controls.find((c) => c.id === "C5")!;
    const offers = landmarksForPick(p, [c5.strip[0] + 40, c5.strip[1]], fitOf(p));
    expect(offers[0]!.map).toBe(c5.map);
    expect(offers[0]!.distanceKm).toBeLessThan(1);
    // 0.01 degrees of latitude at 70 N is 1.11 km (the meridian's 111.6 km a degree there, EPSG:3413's scale about 1).
    const d = landmarksNear(p, [c5.map[0], c5.map[1] + 0.01])[0]!.distanceKm;
    expect(d).toBeGreaterThan(1.09);
    expect(d).toBeLessThan(1.14);
  });
});
