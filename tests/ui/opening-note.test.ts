import { describe, expect, it } from "vitest";
import {
  addControl,
  addStrip,
  addTarget,
  emptyProject,
  isEmptyProject,
  renameProject,
  setMap,
  setStripImage,
  type Autosave,
} from "../../src/state";
import { openingNote, type Kept } from "../../src/ui/page";
import type { PassingNote } from "../../src/ui/panels/diagnostics-panel";
import type { ProjectsUi } from "../../src/ui/projects/projects-ui";

const fresh = emptyProject("Beaufort 1974, strip 3");
const withImage = setStripImage({ name: "strip3.png", key: "k", width: 120, height: 40 })(fresh);
const withControl = addControl({ id: "C1", strip: [1, 2], map: [3, 4], enabled: true })(fresh);

/** The page's opening as a new project's: the projects' own note a PassingNote that holds while the project is empty. */
const advice: PassingNote = (p) =>
  isEmptyProject(p) ? `New project "${p.name}": empty. Open the strip image first.` : undefined;
const projects = (note: string | PassingNote) => ({ openingNote: () => note }) as unknown as ProjectsUi;
const kept = (unavailable?: string, repaired?: string[]): Kept => ({
  autosave: { unavailable } as Autosave,
  saved: { project: fresh, session: undefined, ...(repaired ? { repaired } : {}) },
});

describe("a new project's advice holds while it is empty", () => {
  it("isEmptyProject: no strip image, control or target on any strip, whatever its map or name", () => {
    expect(isEmptyProject(fresh)).toBe(true);
    expect(isEmptyProject(renameProject("Chukchi")(fresh))).toBe(true);
    expect(isEmptyProject(setMap({ kind: "planar", kmPerUnit: 1.852, units: "nmi" })(fresh))).toBe(true);
    expect(isEmptyProject(withImage)).toBe(false);
    // The image taken away again (undone, or closed): empty once more.
    expect(isEmptyProject(setStripImage(undefined)(withImage))).toBe(true);
    expect(isEmptyProject(withControl)).toBe(false);
    expect(isEmptyProject(addTarget({ id: "T1", strip: [5, 5] })(fresh))).toBe(false);
    // A point on a strip other than the current one counts too.
    const second = addStrip()(fresh);
    expect(isEmptyProject(second)).toBe(true);
    expect(isEmptyProject(addControl({ id: "C1", strip: [1, 2], map: [3, 4], enabled: true })(second))).toBe(false);
  });

  it("openingNote follows the project: gone for good with the strip image or the first control, what else it said kept", () => {
    const note = openingNote(projects(advice), kept("blocked", ["target C1 was renamed T1"]));
    if (typeof note !== "function") throw new Error(`a fixed note: ${note}`);
    expect(note(fresh)).toBe(
      `New project "Beaufort 1974, strip 3": empty. Open the strip image first. Repaired on opening: target C1 was renamed T1. ` +
        "This browser's IndexedDB cannot be used (blocked): the project is kept in localStorage, but opened images are not kept across a reload.",
    );
    // Renamed while empty, it still holds, under the new name.
    expect(note(renameProject("Chukchi")(fresh))).toMatch(/^New project "Chukchi": empty\./);
    for (const next of [withImage, withControl]) {
      const each = openingNote(projects(advice), kept("blocked")) as PassingNote;
      expect(each(fresh)).toMatch(/^New project /);
      expect(each(next)).toBe(
        "This browser's IndexedDB cannot be used (blocked): the project is kept in localStorage, but opened images are not kept across a reload.",
      );
      // Undone back to empty: the advice does not come back.
      expect(each(fresh)).not.toMatch(/New project/);
    }
    // Nothing else to say: undefined once the advice goes, so the notice is cleared.
    const alone = openingNote(projects(advice), undefined) as PassingNote;
    expect(alone(fresh)).toMatch(/^New project /);
    expect(alone(withImage)).toBeUndefined();
    expect(alone(fresh)).toBeUndefined();
  });

  it("any other opening note stays as it was, a fixed line", () => {
    expect(openingNote(projects('Reopened your autosaved project "B".'), kept(undefined, ["x"]))).toBe(
      'Reopened your autosaved project "B". Repaired on opening: x.',
    );
    expect(openingNote(projects(""), kept("blocked"))).toMatch(/^This browser's IndexedDB cannot be used \(blocked\)/);
    expect(openingNote(undefined, undefined)).toBe("");
  });
});
