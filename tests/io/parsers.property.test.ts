import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { InputError, ProjectError, guessMapping, parseCsv, readMapped, readPoints } from "../../src/io";
import { readFileSync } from "node:fs";
import { addStrip, readProject, writeProject, type Project } from "../../src/state";

/** Run f; anything thrown must be an instance of `kind`. */
function onlyThrows(kind: new (...a: never[]) => Error, f: () => unknown): void {
  try {
    f();
  } catch (e) {
    if (!(e instanceof kind)) throw new Error(`threw ${e instanceof Error ? `${e.name}: ${e.message}` : String(e)}`);
  }
}

const csvish = fc.string({
  unit: fc.constantFrom(
    "a",
    "1",
    "-",
    ".",
    "e",
    ",",
    "\t",
    '"',
    "\n",
    "\r",
    "#",
    " ",
    "\ufeff",
    "x",
    "id",
    "col",
    "row",
    "lon",
  ),
  maxLength: 120,
});
const jsonish = fc.oneof(
  fc.json({ maxDepth: 6 }),
  fc.string({
    unit: fc.constantFrom(
      "{",
      "}",
      "[",
      "]",
      '"',
      ":",
      ",",
      "1",
      "-",
      "e",
      "__proto__",
      "format",
      "version",
      "project",
      "unbend-project",
      " ",
      "\\",
      "null",
      "true",
    ),
    maxLength: 100,
  }),
);

describe("parsers on arbitrary text throw only their typed errors", () => {
  it(".points", () => {
    fc.assert(
      fc.property(csvish, (text) => onlyThrows(InputError, () => readPoints(text, "f.points"))),
      { numRuns: 2000 },
    );
  });
  it("mapped CSV tables", () => {
    fc.assert(
      fc.property(csvish, (text) =>
        onlyThrows(InputError, () => {
          const t = parseCsv(text, "f.csv");
          readMapped(t, guessMapping(t.header).mapping, ["id", "col", "row"]);
        }),
      ),
      { numRuns: 2000 },
    );
  });
  it("project JSON", () => {
    fc.assert(
      fc.property(jsonish, (text) => onlyThrows(ProjectError, () => readProject(text))),
      { numRuns: 2000 },
    );
  });
  it("project JSON: arbitrary values in a valid file's fields (version 2 with two strips, and version 1)", () => {
    const two = addStrip({
      ...sample(),
      strip: { ...sample().strip, time: { start: "2024-03-01T06:00Z", end: "2024-03-01T06:30Z" } },
    })(sample());
    const bases: [unknown, (string | number)[][]][] = [
      [
        JSON.parse(writeProject(two)),
        [
          ["project", "name"],
          ["project", "current"],
          ["project", "strips"],
          ["project", "strips", 0],
          ["project", "strips", 0, "id"],
          ["project", "strips", 1, "name"],
          ["project", "strips", 0, "model"],
          ["project", "strips", 1, "k"],
          ["project", "strips", 0, "line"],
          ["project", "strips", 0, "line", "p0"],
          ["project", "strips", 1, "time"],
          ["project", "strips", 1, "time", "start"],
          ["project", "strips", 1, "time", "marks"],
          ["project", "map"],
          ["project", "map", "kind"],
          ["project", "strips", 0, "controls"],
          ["project", "strips", 1, "targets"],
          ["project", "strips", 1, "targets", 0, "floe"],
          ["version"],
          ["format"],
        ],
      ],
      [
        JSON.parse(readFileSync(new URL("../fixtures/projects-v1/everything.json", import.meta.url), "utf8")),
        [
          ["project", "name"],
          ["project", "model"],
          ["project", "k"],
          ["project", "strip", "line"],
          ["project", "strip", "line", "p0"],
          ["project", "map"],
          ["project", "map", "kind"],
          ["project", "controls"],
          ["project", "targets"],
          ["version"],
        ],
      ],
    ];
    for (const [base, paths] of bases)
      fc.assert(
        fc.property(fc.constantFrom(...paths), fc.jsonValue({ maxDepth: 3 }), (path, value) => {
          const d = structuredClone(base) as Record<string | number, unknown>;
          let o = d;
          for (const k of path.slice(0, -1)) o = o[k] as Record<string | number, unknown>;
          o[path.at(-1)!] = value;
          onlyThrows(ProjectError, () => readProject(JSON.stringify(d)));
        }),
        { numRuns: 1000 },
      );
  });
});

function sample(over: Partial<Project> = {}): Project {
  return {
    name: "p",
    model: "flightpath",
    strip: { line: { p0: [0, 500], p1: [2500, 500], mirrored: false, pixelAlong: 0.05, pixelAcross: 0.05 } },
    map: { kind: "planar", kmPerUnit: 1, units: "km" },
    controls: [{ id: "A", strip: [1, 2], map: [3, 4], enabled: true }],
    targets: [{ id: "T", strip: [5, 6] }],
    ...over,
  };
}

describe("project file round trip", () => {
  it("write then read gives the same numbers to full precision", () => {
    const d = fc.double({ noNaN: true, noDefaultInfinity: true }).map((x) => (Object.is(x, -0) ? 0 : x));
    const pos = fc.double({ min: 1e-300, max: 1e300, noNaN: true });
    // k within the magnitudes the fit can carry (MIN_SPREAD..MAX_MAGNITUDE); beyond them the file is refused.
    const kValue = fc.double({ min: 1e-100, max: 1e100, noNaN: true });
    fc.assert(
      fc.property(
        fc.array(fc.tuple(d, d, d, d, fc.boolean()), { maxLength: 8 }),
        fc.array(fc.tuple(d, d, fc.option(fc.tuple(d, d), { nil: undefined })), { maxLength: 8 }),
        pos,
        fc.option(kValue, { nil: undefined }),
        (cs, ts, km, k) => {
          const p = sample({
            ...(k !== undefined ? { k } : {}),
            map: { kind: "planar", kmPerUnit: km, units: "u" },
            controls: cs.map(([a, b, x, y, enabled], i) => ({ id: `C${i}`, strip: [a, b], map: [x, y], enabled })),
            targets: ts.map(([a, b, truth], i) => ({ id: `T${i}`, strip: [a, b], ...(truth ? { truth } : {}) })),
          });
          expect(readProject(writeProject(p))).toEqual(p);
        },
      ),
      { numRuns: 300 },
    );
  });
});
