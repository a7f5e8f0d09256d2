// Many strips in one project: the current one edited by every existing command, the strip commands, ids and floes.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { IDENTITY_LINE } from "../../src/strip";
import {
  History,
  addControl,
  addStrip,
  addTarget,
  addTargetOn,
  chooseStrip,
  currentStripId,
  deleteStrip,
  derive,
  emptyStrip,
  floeProblem,
  givenOf,
  mapFrameOf,
  moveControl,
  moveStrip,
  readProject,
  renameControl,
  renameProblem,
  renameStrip,
  setCrab,
  setK,
  setModel,
  setStripTime,
  setTargetFloe,
  stripById,
  stripCount,
  stripNameOf,
  stripsOf,
  switchMapClearing,
  strandedByKind,
  timeProblemOf,
  writeProject,
  type Project,
  type Strip,
} from "../../src/state";

const chukchi = readProject(
  readFileSync(new URL("../../public/samples/chukchi/project.json", import.meta.url), "utf8"),
);
const ids = (p: Project) => stripsOf(p).map((s) => s.strip.id);

/** The sample with a second strip: its own image, model, k and points (some ids the first strip has too). */
function twoStrips(): Project {
  const second: Strip = {
    model: "ling1978",
    k: 1.5,
    crabDegrees: -2.5,
    strip: {
      id: "pass-2",
      name: "Second pass",
      line: chukchi.strip.line,
      time: { start: "2024-03-02T06:00Z", end: "2024-03-02T06:20Z" },
    },
    controls: chukchi.controls.slice(0, 3).map((c) => ({ ...c, strip: [c.strip[0] + 10, c.strip[1]] as const })),
    targets: [{ id: "F1", floe: "F1", strip: [300, 400] }],
  };
  return addStrip(second)(chukchi);
}

describe("strips", () => {
  it("a project of one strip: no id written into it, no others; every command acts as before", () => {
    expect(chukchi.others).toBeUndefined();
    expect(chukchi.strip.id).toBeUndefined();
    expect(stripCount(chukchi)).toBe(1);
    expect(currentStripId(chukchi)).toBe("S1");
    const moved = moveControl("C1", "map", [1, 2])(chukchi);
    expect(Object.keys(moved).sort()).toEqual(Object.keys(chukchi).sort());
    expect(moved.controls[0]!.map).toEqual([1, 2]);
    // Nothing to choose, move or delete.
    expect(chooseStrip("S1")(chukchi)).toBe(chukchi);
    expect(deleteStrip("S1")(chukchi)).toBe(chukchi);
    expect(moveStrip("S1", 0)(chukchi)).toBe(chukchi);
  });

  it("adding a strip writes the first one's id, keeps the new one's when free, and makes it current", () => {
    const p = twoStrips();
    expect(ids(p)).toEqual(["S1", "pass-2"]);
    expect(currentStripId(p)).toBe("pass-2");
    expect(p.model).toBe("ling1978");
    expect(p.k).toBe(1.5);
    expect(p.others!.before[0]!.controls).toBe(chukchi.controls);
    // An empty one next: the current strip's model, the first free S<n>; a taken id is not kept.
    const q = addStrip()(p);
    expect(ids(q)).toEqual(["S1", "pass-2", "S2"]);
    expect(q.model).toBe("ling1978");
    expect(q.k).toBeUndefined();
    expect(q.controls).toEqual([]);
    // Its film as the current strip's (pixel sizes, mirrored); its line a placeholder the first image replaces.
    const film = {
      ...p,
      strip: { ...p.strip, line: { ...p.strip.line, pixelAlong: 0.05, pixelAcross: 0.04, mirrored: true } },
    };
    expect(addStrip()(film).strip.line).toEqual({
      ...IDENTITY_LINE,
      pixelAlong: 0.05,
      pixelAcross: 0.04,
      mirrored: true,
    });
    expect(ids(addStrip(emptyStrip("S1", "flightpath"))(q))).toEqual(["S1", "pass-2", "S2", "S3"]);
  });

  it("every existing command edits the current strip only, and undo gives back each snapshot", () => {
    const h = new History<Project>(twoStrips());
    const start = h.current;
    h.run("move", moveControl("C2", "strip", [1, 1]));
    h.run("model", setModel("affine"));
    h.run("k", setK(undefined));
    expect(h.current.controls.find((c) => c.id === "C2")!.strip).toEqual([1, 1]);
    expect(h.current.others!.before[0]).toBe(start.others!.before[0]);
    h.run("choose", chooseStrip("S1"));
    expect(h.current.model).toBe("flightpath");
    expect(h.current.controls).toBe(chukchi.controls);
    expect(stripById(h.current, "pass-2")!.model).toBe("affine");
    expect(stripById(h.current, "pass-2")!.k).toBeUndefined();
    h.run("move on the first", moveControl("C2", "strip", [2, 2]));
    expect(stripById(h.current, "pass-2")!.controls.find((c) => c.id === "C2")!.strip).toEqual([1, 1]);
    for (let i = 0; i < 5; i++) h.undo();
    expect(h.current).toBe(start);
  });

  it("one id names one point within a strip; the same id on another strip is another point", () => {
    const p = twoStrips();
    // C1 is on both strips; on pass-2 there is no C4.
    expect(addControl({ id: "C4", strip: [0, 0], map: [0, 0], enabled: true })(p).controls.map((c) => c.id)).toEqual([
      "C1",
      "C2",
      "C3",
      "C4",
    ]);
    expect(addControl({ id: "C1", strip: [0, 0], map: [0, 0], enabled: true })(p)).toBe(p);
    expect(renameProblem(p, "C1", "C9")).toBeUndefined();
    expect(renameProblem(p, "C1", "F1")).toBe("there is already a target called F1");
    const renamed = renameControl("C1", "C9")(p);
    expect(stripById(renamed, "S1")!.controls[0]!.id).toBe("C1");
  });

  it("a floe id names one target of a strip; the same floe on another strip links them", () => {
    const p = twoStrips();
    expect(addTarget({ id: "F1b", floe: "F1", strip: [1, 1] })(p)).toBe(p);
    expect(floeProblem(p, "X", "F1")).toBe(
      "floe F1 is target F1 on this strip already (a floe is one point on a strip)",
    );
    const first = chooseStrip("S1")(p);
    const f = first.targets[0]!.id;
    const linked = setTargetFloe(f, " F1 ")(first);
    expect(linked.targets[0]!.floe).toBe("F1");
    expect(setTargetFloe(first.targets[1]!.id, "F1")(linked)).toBe(linked);
    expect(setTargetFloe(f, "")(linked).targets[0]).toEqual(first.targets[0]);
  });

  it("addTargetOn adds to a strip that is not current, the current one staying; as addTarget, never a taken id or floe", () => {
    const first = chooseStrip("S1")(twoStrips());
    const added = addTargetOn("pass-2", { id: "T9", floe: "F2", strip: [5, 6] })(first);
    expect(currentStripId(added)).toBe("S1");
    expect(added.targets).toBe(first.targets);
    expect(stripById(added, "pass-2")!.targets).toEqual([
      ...stripById(first, "pass-2")!.targets,
      { id: "T9", floe: "F2", strip: [5, 6] },
    ]);
    expect(addTargetOn("pass-2", { id: "F1", strip: [5, 6] })(first)).toBe(first);
    expect(addTargetOn("pass-2", { id: "T9", floe: "F1", strip: [5, 6] })(first)).toBe(first);
    expect(addTargetOn("nowhere", { id: "T9", strip: [5, 6] })(first)).toBe(first);
    // The first strip's own target ids are free on the other strip.
    const same = addTargetOn("pass-2", { id: first.targets[1]!.id, strip: [1, 2] })(first);
    expect(stripById(same, "pass-2")!.targets).toHaveLength(2);
  });

  it("rename, reorder and delete strips; the current one stays current, or its neighbour takes over", () => {
    let p = addStrip()(twoStrips());
    p = renameStrip("S2", "  Third  ")(p);
    expect(stripNameOf(stripById(p, "S2")!)).toBe("Third");
    expect(stripNameOf(stripById(p, "S1")!)).toBe("S1");
    expect(renameStrip("S2", "x".repeat(201))(p)).toBe(p);
    expect(stripById(renameStrip("pass-2", "")(p), "pass-2")!.strip).not.toHaveProperty("name");
    p = moveStrip("S2", 0)(p);
    expect(ids(p)).toEqual(["S2", "S1", "pass-2"]);
    expect(currentStripId(p)).toBe("S2");
    expect(moveStrip("S2", 3)(p)).toBe(p);
    const gone = deleteStrip("S2")(p);
    expect(ids(gone)).toEqual(["S1", "pass-2"]);
    expect(currentStripId(gone)).toBe("S1");
    expect(currentStripId(deleteStrip("S1")(chooseStrip("pass-2")(gone)))).toBe("pass-2");
    const last = deleteStrip("pass-2")(chooseStrip("pass-2")(gone));
    expect(ids(last)).toEqual(["S1"]);
    expect(last.others).toBeUndefined();
    expect(deleteStrip("S1")(last)).toBe(last);
  });

  it("a strip's time: set when its marks increase, refused (unchanged) when not", () => {
    const p = chukchi;
    const good = {
      marks: [
        { S: 0, time: "2024-03-01T06:00Z" },
        { S: 100, time: "2024-03-01T06:15Z" },
      ],
    };
    expect(setStripTime(good)(p).strip.time).toEqual(good);
    const bad = {
      marks: [
        { S: 0, time: "2024-03-01T06:00Z" },
        { S: -1, time: "2024-03-01T06:15Z" },
      ],
    };
    expect(setStripTime(bad)(p)).toBe(p);
    expect(timeProblemOf(p, bad)?.path).toBe("marks[1].S");
    expect(setStripTime(undefined)(setStripTime(good)(p))).toEqual(p);
  });

  it("a geographic map without a CRS is one frame for every strip: centred on all their controls", () => {
    const geo: Project = {
      ...twoStrips(),
      map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } },
    };
    const onLonLat = (s: Strip, lon: number): Strip => ({
      ...s,
      controls: s.controls.map((c, i) => ({ ...c, map: [lon + i * 0.1, 70 + i * 0.05] as const })),
    });
    const strips = stripsOf(geo);
    const p = addStrip(onLonLat(strips[1]!, -160))({ ...geo, ...onLonLat(strips[0]!, -166), others: undefined });
    const here = mapFrameOf(p).toPlanar([-163, 70.1]),
      there = mapFrameOf(chooseStrip("S1")(p)).toPlanar([-163, 70.1]);
    expect(here).toEqual(there);
    expect(derive(p).controls).toHaveLength(3);
  });

  it("a change of map kind strands and clears the points of every strip", () => {
    const p = twoStrips();
    const geo = { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } } as const;
    expect(strandedByKind(p, geo)).toEqual({
      controls: chukchi.controls.length + 3,
      truths: chukchi.targets.filter((t) => t.truth).length,
    });
    const cleared = switchMapClearing(geo)(p);
    expect(stripsOf(cleared).every((s) => s.controls.length === 0 && s.targets.every((t) => !t.truth))).toBe(true);
    expect(ids(cleared)).toEqual(ids(p));
  });

  it("a crab from the log belongs to its strip: set, kept through a change of strip, written, given back", () => {
    const p = setCrab(4)(chooseStrip("S1")(twoStrips()));
    expect(p.crabDegrees).toBe(4);
    expect(givenOf(p)).toEqual({ crabDegrees: 4 });
    const second = chooseStrip("pass-2")(p);
    expect(second.crabDegrees).toBe(-2.5);
    expect(givenOf(second)).toEqual({ k: 1.5, crabDegrees: -2.5 });
    expect(chooseStrip("S1")(second).crabDegrees).toBe(4);
    const text = writeProject(p);
    expect(JSON.parse(text).project.strips.map((s: { crabDegrees?: number }) => s.crabDegrees)).toEqual([4, -2.5]);
    const cleared = setCrab(undefined)(p);
    expect("crabDegrees" in cleared).toBe(false);
    expect(setCrab(4)(p)).toBe(p);
    // What no file could hold back is refused before it is kept.
    for (const bad of [Number.NaN, 45, Number.POSITIVE_INFINITY]) expect(() => setCrab(bad)(p)).toThrow(RangeError);
    for (const bad of [0, -1, Number.NaN]) expect(() => setK(bad)(p)).toThrow(RangeError);
    expect(JSON.parse(writeProject(cleared)).project.strips[0]).not.toHaveProperty("crabDegrees");
  });

  it("many strips round-trip through the file: order, current, names, models, k, crab, times, floes", () => {
    const p = renameStrip(
      "S1",
      "First pass",
    )(
      setStripTime({
        marks: [
          { S: 10, time: "2024-03-01T06:00-08:00" },
          { S: 20, time: "2024-03-01T06:05-08:00" },
        ],
      })(chooseStrip("S1")(twoStrips())),
    );
    const text = writeProject(p);
    expect(JSON.parse(text).project.current).toBe("S1");
    expect(readProject(text)).toEqual(p);
    expect(readProject(writeProject(chooseStrip("pass-2")(p)))).toEqual(chooseStrip("pass-2")(p));
  });
});
