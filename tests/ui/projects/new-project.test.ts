import { describe, expect, it } from "vitest";
import { GEOGRAPHIC_MAP, KM_MAP } from "../../../src/state";
import { newProjectMap } from "../../../src/ui/projects/new-project-dialog";

describe("the New project dialog's map", () => {
  it("other units: the unit and km per unit as typed (a nautical mile is 1.852 km exactly, by definition)", () => {
    expect(newProjectMap("units", " nmi ", "1.852")).toEqual({ kind: "planar", units: "nmi", kmPerUnit: 1.852 });
  });

  it("kilometres or geographic: the fields are not read", () => {
    expect(newProjectMap("km", "nmi", "1.852")).toBe(KM_MAP);
    expect(newProjectMap(undefined, "nmi", "1.852")).toBe(KM_MAP);
    expect(newProjectMap("geographic", "", "")).toBe(GEOGRAPHIC_MAP);
  });

  it("other units that cannot be used are said, not made", () => {
    expect(newProjectMap("units", "  ", "1")).toBe("Name the map's unit (or choose kilometres).");
    expect(newProjectMap("units", "nmi", "")).toBe("km per map unit must be a positive number, not ''");
    expect(newProjectMap("units", "nmi", "-2")).toBe("km per map unit must be a positive number, not '-2'");
    expect(newProjectMap("units", "x".repeat(65), "1")).toBe("a unit name of at most 64 characters, please");
  });
});
