import { readFileSync } from "node:fs";
import { afterEach, describe, expect, it, vi } from "vitest";
import { OSM_TILES, type Command, type MapSetup, type Project } from "../../../src/state";
import { mapSetupChanges } from "../../../src/ui/setup/map-setup-changes";
import { readLing1978 } from "../../../src/ui/sample";

/** Whether proj4 is here, and how fetching it goes: here, as tests/setup.ts loads it, unless a test says otherwise. */
const proj4 = vi.hoisted(() => ({ loaded: true, fetched: 0, fetch: (): Promise<void> => Promise.resolve() }));
vi.mock("../../../src/crs", async (original) => ({
  ...(await original<typeof import("../../../src/crs")>()),
  projectionsLoaded: () => proj4.loaded,
  loadProjections: () => {
    proj4.fetched++;
    return proj4.fetch();
  },
}));
afterEach(() => {
  proj4.loaded = true;
  proj4.fetched = 0;
  proj4.fetch = () => Promise.resolve();
});

const ling = readLing1978(
  readFileSync(new URL("../../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;
const geographic: MapSetup = { kind: "geographic", crs: "", tiles: OSM_TILES };

/** The changes on a project of our own, with what they run and say kept, and what they ask of the panel counted. */
function changes(project: Project) {
  const ran: { label: string; after: Project }[] = [],
    said: { text: string; problem: boolean }[] = [];
  const panel = { retried: 0, shown: 0 };
  const handlers = mapSetupChanges(
    {
      project: () => project,
      run: (label: string, command: Command) => ran.push({ label, after: command(project) }),
      say: (text, problem = false) => said.push({ text, problem }),
    },
    () => ({ retry: () => panel.retried++, showProject: () => panel.shown++ }),
  );
  return { handlers, ran, said, panel };
}

/** Ling's project without its controls and true positions: nothing stands in the way of a geographic map. */
const bare: Project = { ...ling, controls: [], targets: ling.targets.map(({ truth: _t, ...t }) => t) };

describe("the map setup panel's changes", () => {
  it("run a setup the project can take as one command, and say nothing", () => {
    const c = changes(ling);
    const next: MapSetup = { ...ling.map, kind: "planar", units: "km", kmPerUnit: 1 };
    expect(c.handlers.onMap(next, "use km")).toBeUndefined();
    expect(c.ran).toHaveLength(1);
    expect(c.ran[0]!.label).toBe("use km");
    expect(c.ran[0]!.after.map).toBe(next);
    expect(c.said).toEqual([]);
    expect(c.panel).toEqual({ retried: 0, shown: 0 });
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

  it("refuse a change of kind the controls are in the way of at once, without fetching proj4", () => {
    proj4.loaded = false;
    const c = changes(ling);
    const why = c.handlers.onMap(geographic, "use a geographic map");
    expect(why).toMatch(/5 controls and 5 true positions/);
    expect(c.said).toEqual([{ text: why, problem: true }]);
    expect(proj4.fetched).toBe(0);
    expect(c.panel).toEqual({ retried: 0, shown: 0 });
  });

  it("wait for proj4 before a geographic setup the project can take, then ask the panel again", async () => {
    proj4.loaded = false;
    const c = changes(bare);
    expect(bare.targets.some((t) => t.truth)).toBe(false);
    expect(c.handlers.onMap(geographic, "use a geographic map")).toBeUndefined();
    expect(c.ran).toEqual([]);
    expect(c.said).toEqual([{ text: "Loading the projection library…", problem: false }]);
    await vi.waitFor(() => expect(c.panel.retried).toBe(1));
    expect(c.panel.shown).toBe(0);
  });

  it("when proj4 cannot be fetched: say so, and the panel shows the project as it is, not asked again", async () => {
    proj4.loaded = false;
    proj4.fetch = () => Promise.reject(new Error("network gone"));
    const c = changes(bare);
    expect(c.handlers.onMap(geographic, "use a geographic map")).toBeUndefined();
    await vi.waitFor(() => expect(c.panel.shown).toBe(1));
    expect(c.panel.retried).toBe(0);
    expect(c.ran).toEqual([]);
    expect(c.said.at(-1)).toEqual({
      text: "The projection library could not be loaded (network gone); the map is unchanged.",
      problem: true,
    });
  });
});
