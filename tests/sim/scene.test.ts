import { describe, expect, it } from "vitest";
import { chukchi, chukchiSceneSpec, CHUKCHI_FLIGHT } from "../../src/sim/chukchi";
import { radarGrey } from "../../src/sim/radar";
import { buildScene, type Outline, type Scene } from "../../src/sim/scene";
import { simulateFlight } from "../../src/sim";

const TRUTH = 1e-9; // km
const SEED = 1978;
const { flight, scene } = chukchi(SEED);

/** Points `d` km outside an outline's bounding circle, all round it. */
const ring = (o: Outline, d: number) =>
  Array.from({ length: 12 }, (_, i) => ({
    X: o.cx + (o.radius + d) * Math.cos((i * Math.PI) / 6),
    Y: o.cy + (o.radius + d) * Math.sin((i * Math.PI) / 6),
  }));

/** The scene as plain data (outlines as arrays), for equality. */
const plain = (s: Scene) => ({
  landmarks: s.landmarks.map((l) => ({
    ...l,
    outline: { ...l.outline, xs: [...l.outline.xs], ys: [...l.outline.ys] },
  })),
  floes: s.floes.map((f) => ({ ...f, outline: { ...f.outline, xs: [...f.outline.xs], ys: [...f.outline.ys] } })),
  lakes: s.lakes.map((o) => [o.cx, o.cy, o.radius]),
});

describe("synthetic Chukchi scene", () => {
  it("is a pure function of its seed", () => {
    const again = chukchi(SEED).scene;
    expect(plain(again)).toEqual(plain(scene));
    for (let i = 0; i < 2000; i++) {
      const S = (i * 0.0631) % 125,
        t = ((i * 7.77) % 50) - 25,
        p = flight.toMap(S, t);
      expect(again.classify(p.X, p.Y)).toBe(scene.classify(p.X, p.Y));
    }
    const other = chukchi(SEED + 1).scene;
    expect(other.floes.map((f) => f.S)).not.toEqual(scene.floes.map((f) => f.S));
    // The landmarks are laid out by hand: a new seed changes their outlines, not their places.
    expect(other.landmarks.map((l) => [l.S, l.t])).toEqual(scene.landmarks.map((l) => [l.S, l.t]));
  });

  it("places every landmark and floe at the flight's exact ground image of its strip position", () => {
    for (const p of [...scene.landmarks, ...scene.floes]) expect(flight.toMap(p.S, p.t)).toBeNearPoint(p, TRUTH);
    expect(scene.floes.map((f) => f.id)).toEqual(scene.floes.map((_, i) => `F${i + 1}`));
    const S = scene.floes.map((f) => f.S);
    expect(S).toEqual([...S].sort((a, b) => a - b));
  });

  it("classifies landmarks: islands and the spit's tip are land at sea, lakes are water on land", () => {
    for (const l of scene.landmarks) {
      const at = scene.classify(l.X, l.Y),
        around = ring(l.outline, 0.2).map((p) => scene.classify(p.X, p.Y));
      if (l.kind === "lake") {
        expect(at, l.id).toBe("water");
        expect(new Set(around), l.id).toEqual(new Set(["land"]));
        expect(scene.seaward(l.X, l.Y)).toBeLessThan(-5);
      } else {
        expect(at, l.id).toBe("land");
        expect(scene.seaward(l.X, l.Y), l.id).toBeGreaterThan(1);
      }
      if (l.kind === "island") for (const s of around) expect(["water", "fastIce"], l.id).toContain(s);
    }
  });

  it("puts floes in open water, clear of the fast ice, and keeps the open sea and the inland plain apart", () => {
    expect(scene.floes).toHaveLength(36);
    for (const f of scene.floes) {
      expect(scene.classify(f.X, f.Y), f.id).toBe("floe");
      for (const p of ring(f.outline, 0.2)) expect(scene.classify(p.X, p.Y), f.id).toBe("water");
    }
    for (const S of [10, 40, 70, 100]) {
      const sea = flight.toMap(S, 40),
        plain = flight.toMap(S, -40),
        near = flight.toMap(S, -6.5);
      expect(scene.classify(sea.X, sea.Y)).toBe("water");
      expect(scene.seaward(sea.X, sea.Y)).toBeGreaterThan(30);
      expect(scene.seaward(plain.X, plain.Y)).toBeLessThan(-30);
      // The coast runs about 6.5 km right of the track, within its wiggles.
      expect(Math.abs(scene.seaward(near.X, near.Y))).toBeLessThan(2.5);
    }
  });

  it("has a band of fast ice between the land and the open water", () => {
    for (let S = 5; S < 125; S += 10) {
      const seen: string[] = [];
      for (let t = -15; t <= 5; t += 0.05) {
        const p = flight.toMap(S, t),
          s = scene.classify(p.X, p.Y);
        if (scene.seaward(p.X, p.Y) > -0.5 && seen[seen.length - 1] !== s) seen.push(s);
      }
      expect(seen.slice(0, 3), `S = ${S}`).toEqual(["land", "fastIce", "water"]);
    }
  });

  it("refuses landmarks that cannot stand where they are put", () => {
    const spec = chukchiSceneSpec(SEED),
      f = simulateFlight(CHUKCHI_FLIGHT);
    const lakeAtSea = { ...spec, landmarks: [{ id: "L", kind: "lake" as const, S: 50, t: 10, size: 1 }] };
    expect(() => buildScene(f, lakeAtSea)).toThrow(/L \(lake.*must lie on land/);
    const islandAshore = { ...spec, landmarks: [{ id: "I", kind: "island" as const, S: 50, t: -20, size: 0.5 }] };
    expect(() => buildScene(f, islandAshore)).toThrow(/I \(island.*sea or fast ice/);
    const crowded = { ...spec, floes: { ...spec.floes, count: 3, radius: [30, 40] as const } };
    expect(() => buildScene(f, crowded)).toThrow(/floes fit/);
  });
});

describe("radar grey levels", () => {
  const mean = (s: Parameters<typeof radarGrey>[0], t: number) => {
    let sum = 0;
    for (let i = 0; i < 400; i++) sum += radarGrey(s, i * 0.37, i * 0.11, t, 25, (i % 8) / 8 + 0.01, 1);
    return sum / 400;
  };

  it("ranks floes over land over fast ice over water, and the nadir band is dark", () => {
    expect(mean("floe", 10)).toBeGreaterThan(mean("land", 10) + 30);
    expect(mean("land", 10)).toBeGreaterThan(mean("fastIce", 10) + 30);
    expect(mean("fastIce", 10)).toBeGreaterThan(mean("water", 10) + 30);
    expect(mean("floe", 0)).toBeLessThan(20);
    expect(mean("land", 24)).toBeLessThan(mean("land", 2));
  });
});

describe("the scene along any flight", () => {
  it("samples the track up to the landing even where duration * n / n rounds past it", () => {
    // 1427.7353662744717 * 1000 / 1000 = 1427.735366274472, past the flight's end: positionAt threw.
    const duration = 1427.7353662744717;
    expect((duration * 1000) / 1000).toBeGreaterThan(duration);
    const f = simulateFlight({ ...CHUKCHI_FLIGHT, manoeuvres: [{ kind: "straight", duration }] });
    expect(f.duration).toBe(duration);
    expect(buildScene(f, chukchiSceneSpec(SEED)).floes).toHaveLength(36);
  });
});
