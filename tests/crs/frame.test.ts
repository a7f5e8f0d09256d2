import { describe, expect, it } from "vitest";
import { centreOf, localAeqd, planarFrame, projectedFrame, resolveCrs } from "../../src/crs";

describe("map frames", () => {
  it("planar: coordinates pass through; km per unit must be positive", () => {
    const f = planarFrame(20 / 12.6);
    expect(f.toPlanar([6.8, 7.7])).toEqual([6.8, 7.7]);
    expect(() => planarFrame(0)).toThrow(/positive/);
  });

  it("EPSG:3413 matches PROJ's published values (NSIDC polar stereographic north)", () => {
    // cs2cs EPSG:4326 EPSG:3413 for (lat 70, lon -160): the polar stereographic with lat_ts 70, lon_0 -45.
    // Check against the closed form instead of a stored number: on lat_ts the scale is 1 and
    // rho = a m_c t / t_c reduces, at lat = lat_ts, to a m_c = a cos(70)/sqrt(1 - e^2 sin^2 70).
    const def = resolveCrs("EPSG:3413");
    if (def instanceof Error) throw def;
    const f = projectedFrame(def);
    const a = 6378137,
      e2 = 0.00669437999014;
    const phi = (70 * Math.PI) / 180;
    const rho = (a * Math.cos(phi)) / Math.sqrt(1 - e2 * Math.sin(phi) ** 2);
    const [X, Y] = f.toPlanar([-45 + 90, 70]);
    // lon = 45: 90 degrees east of the central meridian: X = rho, Y = 0.
    expect(X).toBeCloseTo(rho, 3);
    expect(Math.abs(Y)).toBeLessThan(1e-3);
    expect(f.kmPerUnit).toBe(0.001);
    const back = f.fromPlanar(X, Y);
    expect(back[0]).toBeCloseTo(45, 9);
    expect(back[1]).toBeCloseTo(70, 9);
  });

  it("the local azimuthal equidistant projection keeps distances from its centre", () => {
    const f = projectedFrame(localAeqd(-163, 70.5));
    expect(f.toPlanar([-163, 70.5]).map((v) => Math.abs(v) < 1e-6)).toEqual([true, true]);
    // One degree of latitude north of the centre on WGS 84 at 70.5-71.5 N is about 111.6 km of meridian arc.
    const [X, Y] = f.toPlanar([-163, 71.5]);
    expect(Math.abs(X)).toBeLessThan(1e-6);
    expect(Y / 1000).toBeGreaterThan(111.5);
    expect(Y / 1000).toBeLessThan(111.7);
  });

  it("reads EPSG codes, UTM zones and proj strings, and says what is wrong otherwise", () => {
    expect(resolveCrs("epsg:32604")).toMatch(/\+proj=utm \+zone=4 \+datum/);
    expect(resolveCrs("EPSG:32704")).toMatch(/\+zone=4 \+south/);
    expect(resolveCrs("UTM 4N")).toMatch(/\+zone=4 /);
    expect(resolveCrs("+proj=stere +lat_0=90 +lon_0=0 +units=m")).toMatch(/^\+proj=stere/);
    expect(String(resolveCrs("EPSG:4326"))).toMatch(/not a projected CRS/);
    expect(String(resolveCrs("EPSG:2193"))).toMatch(/not one this app knows offline/);
    expect(String(resolveCrs("UTM 61N"))).toMatch(/does not exist/);
    expect(String(resolveCrs("mercator please"))).toMatch(/is not a CRS/);
  });

  it("centres lon/lat points across the antimeridian", () => {
    const [lon, lat] = centreOf([
      [179, 60],
      [-179, 62],
    ])!;
    expect(Math.abs(Math.abs(lon) - 180)).toBeLessThan(1e-9);
    expect(lat).toBeCloseTo(61, 12);
    expect(centreOf([])).toBeUndefined();
  });
});
