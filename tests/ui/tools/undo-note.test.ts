import { describe, expect, it } from "vitest";
import { pastTense, undoNote } from "../../../src/ui/tools/undo-note";

describe("what undo says", () => {
  it("puts the step's verb in the past tense", () => {
    expect(undoNote("undo", "add target T6")).toBe("Undid: added target T6.");
    expect(undoNote("redo", "move D on the map")).toBe("Redid: moved D on the map.");
    expect(pastTense("switch the model to tps")).toBe("switched the model to tps");
    expect(pastTense("draw the flight line")).toBe("drew the flight line");
    expect(pastTense("set the pixel sizes")).toBe("set the pixel sizes");
    expect(pastTense("rename the project to Alpha")).toBe("renamed the project to Alpha");
  });
  it("keeps a label that does not start with a known verb, and never reads the prototype", () => {
    expect(pastTense("targets")).toBe("targets");
    expect(pastTense("constructor of x")).toBe("constructor of x");
    expect(pastTense("")).toBe("");
  });
});
