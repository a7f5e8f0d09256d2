import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { OSM_TILES, type Command, type MapSetup, type Project } from "../../../src/state";
import { mapSetupChanges } from "../../../src/ui/setup/map-setup-changes";
import { readLing1978 } from "../../../src/ui/sample";

const ling = readLing1978(
  readFileSync(new URL("../../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;
const geographic: MapSetup = { kind: "geographic", crs: "", tiles: OSM_TILES };

/** The changes on a project of our own, with what they run and say kept (proj4 is loaded in the tests: nothing waits). */
function changes(project: Project) {
  const ran: { label: string; after: Project }[] = [],
    said: { text: string; problem: boolean }[] = [];
  let retried = 0;
  const handlers = mapSetupChanges(
    {
      project: () => project,
      run: (label: string, command: Command) => ran.push({ label, after: command(project) }),
      say: (text, problem = false) => said.push({ text, problem }),
    },
    () => retried++,
  );
  return { handlers, ran, said, retried: () => retried };
}

describe("the map setup panel's changes", () => {
  it("run a setup the project can take as one command, and say nothing", () => {
    const c = changes(ling);
    const next: MapSetup = { ...ling.map, kind: "planar", units: "km", kmPerUnit: 1 };
    expect(c.handlers.onMap(next, "use km")).toBeUndefined();
    expect(c.ran).toHaveLength(1);
    expect(c.ran[0]!.label).toBe("use km");
    expect(c.ran[0]!.after.map).toBe(next);
    expect(c.said).toEqual([]);
    expect(c.retried()).toBe(0);
  });

  it("refuse a change of kind that would strand the controls: said as a problem, nothing run", () => {
    const c = changes(ling);
    const why = c.handlers.onMap(geographic, "use a geographic map");
    expect(why).toMatch(/5 controls/);
    expect(c.ran).toEqual([]);
    expect(c.said).toEqual([{ text: why, problem: true }]);
  });

  it("switch and clear when asked, saying how many controls went", () => {
    const c = changes(ling);
    c.handlers.onSwitchClearing(geographic, "use a geographic map (removing the controls)");
    expect(c.ran).toHaveLength(1);
    expect(c.ran[0]!.after.controls).toEqual([]);
    expect(c.ran[0]!.after.map).toBe(geographic);
    expect(c.said).toEqual([
      {
        text: "Now a geographic map; removed 5 controls and the true positions. Ctrl+Z brings them back.",
        problem: false,
      },
    ]);
  });
});
