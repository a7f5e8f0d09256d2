import { readFileSync } from "node:fs";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { circle } from "../../../src/sim";
import {
  addStrip,
  chooseStrip,
  currentStrip,
  deleteStrip,
  moveControl,
  onStrip,
  readProject,
  setMap,
  stripFrameOf,
  withStrips,
  type Project,
} from "../../../src/state";
import { FitLoop } from "../../../src/ui/fit/fit-loop";
import { solve, type Outcome, type Solution } from "../../../src/ui/fit/fitting";
import { readLing1978 } from "../../../src/ui/sample";

const ling = readLing1978(
  readFileSync(new URL("../../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;

/** Ling's strip and map with the controls of a constant-bank circle: the full fit picks the arc path, a quick fit without its choices the spline. */
function onCircle(): Project {
  const frame = stripFrameOf(ling);
  const controls = circle({ seed: 4 }).controls.map((c, i) => ({
    id: `C${i}`,
    strip: frame.toPixel(c.S, c.t),
    map: [c.X, c.Y] as const,
    enabled: true,
  }));
  return { ...ling, controls };
}

/** Two strips, S1 current, of the same circle: the full fit of either picks the arc path, a quick fit without its choices the spline. */
function twoCircleStrips(): Project {
  const s = currentStrip(onCircle());
  const strip = (id: string) => ({ ...s, strip: { ...s.strip, id } });
  return withStrips(onCircle(), [strip("S1"), strip("S2")], 0);
}

const pathOf = (s: Solution | undefined) => {
  const d = s?.diagnostics;
  return d?.model === "flightpath" ? d.details.path : undefined;
};

/** The path model of the latest drawing. */
const lastPath = (host: { drawn: { solution: Solution | undefined }[] }) => pathOf(host.drawn.at(-1)!.solution);

/** A fit loop on a project of our own, with its drawings, comparisons and animation frames kept. */
function loop(start: Project) {
  const drawn: { project: Project; outcome: Outcome; solution: Solution | undefined }[] = [];
  const checked: Solution[] = [];
  const host = { current: start, drawn, checked };
  const fits = new FitLoop({
    project: () => host.current,
    draw: (project, outcome, solution) => drawn.push({ project, outcome, solution }),
    checked: (solution) => checked.push(solution),
  });
  return { host, fits };
}

/** Node has no Worker: the full fit is answered here in a later task, which this waits for. */
const answered = () => new Promise((r) => setTimeout(r, 0));

let frames: FrameRequestCallback[] = [];
const nextFrame = () => frames.splice(0).forEach((f) => f(0));

beforeEach(() => {
  frames = [];
  vi.stubGlobal("requestAnimationFrame", (f: FrameRequestCallback) => frames.push(f));
});
afterEach(() => vi.unstubAllGlobals());

describe("the fit loop", () => {
  it("draws a quick fit at once, then only the latest edit's full fit, checked", async () => {
    const { host, fits } = loop(ling);
    const edited = moveControl(ling.controls[0]!.id, "map", [
      ling.controls[0]!.map[0] + 0.05,
      ling.controls[0]!.map[1],
    ])(ling);
    fits.update(ling);
    host.current = edited;
    fits.update(edited);
    expect(host.drawn.map((d) => d.solution?.checked)).toEqual([false, false]);
    await answered();
    // The first edit's answer is stale: one full fit drawn, for the project as it stands.
    expect(host.drawn).toHaveLength(3);
    expect(host.drawn[2]!.project).toBe(edited);
    expect(host.drawn[2]!.solution?.checked).toBe(true);
    expect(host.checked).toHaveLength(1);
    expect(host.checked[0]!.project).toBe(edited);
    expect(fits.lastGood).toBe(host.checked[0]);
    expect(fits.drawTimes).toHaveLength(3);
  });

  it("fits a model that does not refit itself in full here, with no worker answer after it", async () => {
    const paper = { ...ling, model: "ling1978" };
    const { host, fits } = loop(paper);
    fits.update(paper);
    await answered();
    expect(host.drawn).toHaveLength(1);
    expect(host.drawn[0]!.solution?.checked).toBe(true);
    expect(host.checked).toHaveLength(1);
  });

  it("refits a drag with the last full fit's choices, once a frame, at the latest position", async () => {
    const p = onCircle();
    const { host, fits } = loop(p);
    fits.update(p);
    await answered();
    expect(pathOf(fits.lastGood)).toBe("arc");
    const c = p.controls[3]!,
      n = host.drawn.length;
    fits.drag(c.id, "map", [c.map[0] + 0.01, c.map[1]]);
    fits.drag(c.id, "map", [c.map[0] + 0.02, c.map[1]]);
    expect(fits.dragging).toBe(true);
    nextFrame();
    expect(host.drawn).toHaveLength(n + 1);
    const frame = host.drawn[n]!;
    expect(frame.project.controls[3]!.map).toEqual([c.map[0] + 0.02, c.map[1]]);
    expect(pathOf(frame.solution)).toBe("arc");
    // Without the held choices the same quick fit would flip to the spline path mid-drag.
    const fresh = solve(frame.project, true);
    expect(fresh.ok && pathOf(fresh.solution)).toBe("spline");
    // A drag frame is not a full fit: the last good one stays for the tools.
    expect(fits.lastGood?.project).toBe(p);
  });

  it("fits another strip's first quick fit without this strip's choices, and takes its own once its full fit is in", async () => {
    const both = twoCircleStrips();
    const { host, fits } = loop(both);
    fits.update(both);
    await answered();
    expect(pathOf(fits.lastGood)).toBe("arc");
    const second = onStrip(both, "S2")!;
    host.current = second;
    fits.update(second);
    // The first strip's choices would hold the arc path: this quick fit is the second strip's own.
    const first = host.drawn[host.drawn.length - 1]!;
    expect(first.project).toBe(second);
    expect(pathOf(first.solution)).toBe("spline");
    await answered();
    expect(pathOf(fits.lastGood)).toBe("arc");
    expect(fits.lastGood?.project).toBe(second);
    // Its own choices are held from now on: an edit's quick fit keeps the arc path.
    const c = second.controls[3]!;
    const edited = moveControl(c.id, "map", [c.map[0] + 0.01, c.map[1]])(second);
    host.current = edited;
    fits.update(edited);
    expect(lastPath(host)).toBe("arc");
  });

  it("keeps each strip's own choices across a switch to another strip and back", async () => {
    const both = twoCircleStrips();
    const { host, fits } = loop(both);
    fits.update(both);
    await answered();
    const second = (host.current = chooseStrip("S2")(both));
    fits.update(second);
    await answered();
    expect(fits.lastGood?.project).toBe(second);
    // Back on the first strip (the very snapshot it was fitted in): its quick fit is its full fit's, no spline drawn first.
    const back = (host.current = chooseStrip("S1")(second));
    expect(back.strip).toBe(both.strip);
    fits.update(back);
    expect(lastPath(host)).toBe("arc");
  });

  it("forgets a deleted strip's choices: a new strip under its id chooses afresh", async () => {
    const p = onCircle();
    const { host, fits } = loop(p);
    fits.update(p);
    await answered();
    const two = (host.current = addStrip({ ...currentStrip(p), strip: { ...p.strip, id: "S2" } })(p));
    expect(two.strip.line).toBe(p.strip.line);
    fits.update(two);
    await answered();
    expect(pathOf(fits.lastGood)).toBe("arc");
    const one = (host.current = deleteStrip("S2")(two));
    fits.update(one);
    await answered();
    // Another strip S2, on the same (shared placeholder) flight line object, with the same controls.
    const again = (host.current = addStrip({ ...currentStrip(p), strip: { ...p.strip, id: "S2" } })(one));
    expect(again.strip.line).toBe(two.strip.line);
    fits.update(again);
    expect(lastPath(host)).toBe("spline");
  });

  it("keeps the choices across a map setup edit the map frame does not read, and chooses afresh on one it does", async () => {
    const p = onCircle();
    if (p.map.kind !== "planar") throw new Error("a planar map expected");
    const { host, fits } = loop(p);
    fits.update(p);
    await answered();
    // The unit's name and a scanned map placed under the controls: the same frame, the same fit.
    const image = { name: "map.png", width: 100, height: 100, world: [1, 0, 0, -1, 0, 100] as const };
    const relabelled = (host.current = setMap({ ...p.map, units: "quarter inch", image })(p));
    fits.update(relabelled);
    expect(lastPath(host)).toBe("arc");
    await answered();
    // Another km per unit is another frame: its first quick fit chooses afresh.
    const rescaled = (host.current = setMap({ ...p.map, kmPerUnit: 2 * p.map.kmPerUnit })(relabelled));
    fits.update(rescaled);
    expect(lastPath(host)).toBe("spline");
  });

  it("leaves the full fit's choices for the rest of a drag once its quick fit strays from them, and takes them again after the drop", async () => {
    // The Chukchi sample's C7 dragged 6 km (tests/ui/fit/strayed.test.ts): with the choices k runs 11 % off.
    const chukchi = readProject(
      readFileSync(new URL("../../../public/samples/chukchi/project.json", import.meta.url), "utf8"),
    );
    const { host, fits } = loop(chukchi);
    fits.update(chukchi);
    await answered();
    const c = chukchi.controls.find((x) => x.id === "C7")!;
    fits.drag(c.id, "map", [c.map[0] + 0.4, c.map[1] - 0.3]);
    nextFrame();
    expect(fits.leftChoices).toBe(false);
    fits.drag(c.id, "map", [c.map[0] + 4.77, c.map[1] - 3.65]);
    nextFrame();
    expect(fits.leftChoices).toBe(true);
    // Back near where it was, the frame is still the fit without the choices: one fit a frame.
    fits.drag(c.id, "map", [c.map[0] + 0.4, c.map[1] - 0.3]);
    nextFrame();
    const frame = host.drawn[host.drawn.length - 1]!;
    const fresh = solve(frame.project, true);
    if (!fresh.ok || !frame.outcome.ok) throw new Error("refused");
    expect(frame.outcome.solution.diagnostics).toEqual(fresh.solution.diagnostics);
    fits.drop();
    expect(fits.leftChoices).toBe(false);
  });

  it("ignores the full fit's answer during a drag, draws no frame after the drop, and asks again on the drop's edit", async () => {
    const { host, fits } = loop(ling);
    const c = ling.controls[0]!,
      to = [c.map[0] + 0.05, c.map[1]] as const;
    fits.update(ling);
    fits.drag(c.id, "map", to);
    await answered();
    expect(host.drawn).toHaveLength(1);
    fits.drop();
    expect(fits.dragging).toBe(false);
    nextFrame();
    expect(host.drawn).toHaveLength(1);
    const dropped = (host.current = moveControl(c.id, "map", to)(ling));
    fits.update(dropped);
    await answered();
    expect(host.drawn).toHaveLength(3);
    expect(host.drawn[2]!.project).toBe(dropped);
    expect(host.drawn[2]!.solution?.checked).toBe(true);
  });

  it("keeps the last good fit on a refusal and over a map edit the frame does not read, and forgets it for another map frame", () => {
    const { host, fits } = loop(ling);
    fits.update(ling);
    const good = fits.lastGood;
    expect(good).toBeDefined();
    const refused = { ...ling, model: "no-such-model" };
    fits.update(refused);
    expect(host.drawn[1]!.outcome.ok).toBe(false);
    expect(host.drawn[1]!.solution).toBe(good);
    fits.newMap(ling.map);
    expect(fits.lastGood).toBe(good);
    if (ling.map.kind !== "planar") throw new Error("Ling's map is planar");
    // Another unit's name: the same coordinates, so the fit still stands (the tools predict with it).
    fits.newMap({ ...ling.map, units: "quarter inch" });
    expect(fits.lastGood).toBe(good);
    fits.newMap({ ...ling.map, kmPerUnit: 2 * ling.map.kmPerUnit });
    expect(fits.lastGood).toBeUndefined();
  });

  it("a rename refits nothing: the full fit drawn (leave-one-out and all) stands for the renamed project", async () => {
    const { host, fits } = loop(ling);
    fits.update(ling);
    await answered();
    const full = fits.lastGood!;
    expect(full.checked).toBe(true);
    const renamed = (host.current = { ...ling, name: "Ling 1978, Alaska (copy)" });
    fits.update(renamed);
    await answered();
    const after = fits.lastGood!;
    expect(after.project).toBe(renamed);
    expect(after.checked).toBe(true);
    expect(after.fit).toBe(full.fit);
    expect(after.diagnostics).toBe(full.diagnostics);
    expect(host.checked).toHaveLength(1);
    // Anything else changed with the name is a change: refitted.
    const moved = (host.current = moveControl("B", "map", [18.6, 0])({ ...renamed, name: "other" }));
    fits.update(moved);
    expect(fits.lastGood!.fit).not.toBe(full.fit);
    expect(fits.lastGood!.checked).toBe(false);
  });
});
