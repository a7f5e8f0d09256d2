import { describe, expect, it } from "vitest";
import type { ProjectEntry } from "../../../src/state";
import { chooseOpening, leaveOpenedNote, openedName, pageUrl, takeOpenedNote } from "../../../src/ui/projects/opening";
import { MemoryStorage } from "../../state/fixtures/memory-storage";

const SAMPLES = [
  { id: "ling1978", name: "Ling 1978, Alaska" },
  { id: "chukchi", name: "Synthetic Chukchi strip" },
];
const entry = (id: string, name: string, modified: number, template?: string): ProjectEntry => ({
  id,
  name,
  created: 1,
  modified,
  ...(template ? { template } : {}),
});
const list = [entry("p-b", "Beaufort", 30), entry("p-a", "Ling 1978, Alaska (copy)", 20, "ling1978")];
const q = (s: string) => new URLSearchParams(s);

describe("what the page opens", () => {
  it("with no projects: the first sample, as a template whose copy is named apart", () => {
    const { opening, missing } = chooseOpening(q(""), [], SAMPLES, undefined, 5);
    expect(missing).toBeUndefined();
    expect(opening.kind).toBe("template");
    expect(opening.entry).toMatchObject({ name: "Ling 1978, Alaska (copy)", template: "ling1978", created: 5 });
    // A copy already in the list: the next one is named apart.
    expect(chooseOpening(q("?sample=ling1978"), list, SAMPLES, undefined).opening.entry.name).toBe(
      "Ling 1978, Alaska (copy 2)",
    );
  });
  it("the project named; else the one opened last; else the one changed last", () => {
    expect(chooseOpening(q("?project=p-a&created=1"), list, SAMPLES, "p-b").opening).toMatchObject({
      kind: "own",
      entry: { id: "p-a" },
      created: true,
    });
    expect(chooseOpening(q(""), list, SAMPLES, "p-a").opening.entry.id).toBe("p-a");
    expect(chooseOpening(q(""), list, SAMPLES, "p-gone").opening.entry.id).toBe("p-b");
  });
  it("a sample named opens as a template even with projects; an unknown one as the first sample", () => {
    const c = chooseOpening(q("?sample=chukchi"), list, SAMPLES, "p-a").opening;
    expect(c).toMatchObject({ kind: "template", sample: { id: "chukchi" } });
    expect(chooseOpening(q("?sample=nope"), list, SAMPLES, "p-a").opening).toMatchObject({
      sample: { id: "ling1978" },
    });
  });
  it("a project this browser does not have is said, and the usual one opens", () => {
    const { opening, missing } = chooseOpening(q("?project=p-elsewhere"), list, SAMPLES, undefined);
    expect(missing).toBe("p-elsewhere");
    expect(opening.entry.id).toBe("p-b");
    expect(chooseOpening(q("?project=p-elsewhere"), [], SAMPLES, undefined)).toMatchObject({
      opening: { kind: "template" },
      missing: "p-elsewhere",
    });
  });
  it("addresses keep the page's path and drop the other parameters", () => {
    const href = "http://127.0.0.1:4186/app/?project=p-a&deleted=p-x&other=1";
    expect(pageUrl({ sample: "chukchi" }, href)).toBe("http://127.0.0.1:4186/app/?other=1&sample=chukchi");
    expect(pageUrl({ project: "Ling 1978, Alaska" }, href)).toBe(
      "http://127.0.0.1:4186/app/?other=1&project=Ling+1978%2C+Alaska",
    );
  });
});

describe("a project file opened as a project of its own", () => {
  it("is named as the file names it, set apart from the list's names; a file without a usable name, after the file", () => {
    const taken = ["Strip 14 geographic", "Strip 12 (1975), Beaufort"];
    expect(openedName("Strip 12 (1975), Beaufort", "dl.unbend.json", taken)).toBe("Strip 12 (1975), Beaufort (2)");
    expect(openedName("Strip 13", "dl.unbend.json", taken)).toBe("Strip 13");
    expect(openedName("   ", "Strip 14 geographic.unbend.json", taken)).toBe("Strip 14 geographic (2)");
    expect(openedName("", "beaufort.JSON", [])).toBe("beaufort");
    expect(openedName("", ".json", [])).toBe(".json");
  });
  it("leaves the next page a note for that project, said once: a reload says it no more", () => {
    const tab = new MemoryStorage();
    leaveOpenedNote("p-new", "Opened x.unbend.json as a project of its own", tab);
    expect(takeOpenedNote("p-other", tab)).toBeUndefined();
    expect(takeOpenedNote("p-new", tab)).toBe("Opened x.unbend.json as a project of its own");
    expect(takeOpenedNote("p-new", tab)).toBeUndefined();
    // A tab whose storage refuses: no note, and nothing thrown.
    tab.full = true;
    leaveOpenedNote("p-new", "lost", tab);
    expect(takeOpenedNote("p-new", tab)).toBeUndefined();
    expect(takeOpenedNote("p-new", undefined)).toBeUndefined();
  });
});
