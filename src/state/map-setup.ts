import { ProjectionsLoading, centreOf, resolveCrs } from "../crs";
import { insecureTileProblem, validateTileUrl } from "../io";
import type { Command } from "./commands";
import { allControls, type MapSetup, type Project } from "./project";
import { currentIndex, stripsOf, withStrips } from "./strips";
import { rasterBoundsProblem } from "./raster-bounds";

/**
 * Checks for a map setup as a person types it (DESIGN, "Map frame"): the tile URL, km per unit,
 * the CRS; and the rule for switching between a planar and a geographic map, whose map
 * coordinates mean different things ([X, Y] in map units against [lon, lat]).
 */

/** Longest tile URL or attribution accepted (a URL template is short; this stops pasted junk). */
const TEXT_MAX = 2000;

/**
 * Why an XYZ tile URL template cannot be used, or undefined when it can (the empty string is
 * "no tiles"). It must be https (or http on localhost / 127.0.0.1, as the page's CSP allows) and
 * name {z}, {x} and {y} (or {-y}), as validateTileUrl checks for project files; anything else
 * (javascript:, data:, a file path) is refused, since the
 * browser fetches it for every tile.
 *
 * @example tileUrlProblem("https://tile.openstreetmap.org/{z}/{x}/{y}.png") // undefined
 */
export function tileUrlProblem(url: string): string | undefined {
  const u = url.trim();
  if (u === "") return undefined;
  if (u.length > TEXT_MAX) return `a tile URL of at most ${TEXT_MAX} characters, please`;
  // The file format's rule first (scheme, placeholders, a well-formed URL), then what the page can show.
  const why = validateTileUrl(u) ?? insecureTileProblem(u);
  if (why) return why;
  const parsed = new URL(u.replace(/\{[^}]*\}/g, "0"));
  if (parsed.username || parsed.password) return "the tile URL must not carry a user name or password";
  return undefined;
}

/** Why a planar map's km per unit cannot be used (it must be a positive finite number). */
export function kmPerUnitProblem(raw: string): string | undefined {
  const v = Number(raw);
  if (raw.trim() === "" || !Number.isFinite(v) || !(v > 0))
    return `km per map unit must be a positive number, not '${raw}'`;
  return undefined;
}

/**
 * A CRS as written: fine (empty is fine too: the local projection about the controls), a problem,
 * or not to be judged yet: a proj string that reads right, while the projection library that
 * checks it further is still loading.
 */
export type CrsCheck =
  | { readonly kind: "ok" }
  | { readonly kind: "bad"; readonly problem: string }
  | { readonly kind: "loading"; readonly note: string };

/** The CRS field's check (see CrsCheck). */
export function checkCrs(text: string): CrsCheck {
  if (text.trim() === "") return { kind: "ok" };
  const r = resolveCrs(text);
  if (r instanceof ProjectionsLoading) return { kind: "loading", note: r.message };
  return r instanceof Error ? { kind: "bad", problem: r.message } : { kind: "ok" };
}

/** Why a CRS as written cannot be used now (while the projection library loads, a proj string cannot, and says so). */
export function crsProblem(text: string): string | undefined {
  const c = checkCrs(text);
  return c.kind === "ok" ? undefined : c.kind === "bad" ? c.problem : c.note;
}

/** How many map positions a change of map kind would strand: controls, and targets' true positions, on every strip. */
export function strandedByKind(p: Project, next: MapSetup): { controls: number; truths: number } {
  if (p.map.kind === next.kind) return { controls: 0, truths: 0 };
  const strips = stripsOf(p);
  return {
    controls: strips.reduce((n, s) => n + s.controls.length, 0),
    truths: strips.reduce((n, s) => n + s.targets.filter((t) => t.truth).length, 0),
  };
}

/**
 * Why the map setup cannot become `next`, or undefined when it can: a bad tile URL, CRS or km
 * per unit; or a change of kind while controls or true positions hold coordinates of the old
 * kind (a planar X, Y read as lon/lat, or the reverse, is a wrong point, not a converted one).
 */
export function mapSetupProblem(p: Project, next: MapSetup): string | undefined {
  if (next.kind === "planar") {
    if (!(next.kmPerUnit > 0) || !Number.isFinite(next.kmPerUnit)) return "km per map unit must be a positive number";
    if (next.units.length > 64) return "a unit name of at most 64 characters, please";
  } else {
    const why = tileUrlProblem(next.tiles.url) ?? crsProblem(next.crs);
    if (why) return why;
    if (next.tiles.attribution.length > TEXT_MAX) return `an attribution of at most ${TEXT_MAX} characters, please`;
    const bounds = next.raster && rasterBoundsProblem(next.raster.bounds);
    if (bounds) return bounds.message;
  }
  return kindSwitchProblem(p, next);
}

/**
 * Why the project cannot switch to `next`'s kind as it stands, or undefined when it can: the
 * controls or true positions it holds in the old kind's coordinates. Needs no projection library.
 */
export function kindSwitchProblem(p: Project, next: MapSetup): string | undefined {
  const { controls, truths } = strandedByKind(p, next);
  if (controls || truths) {
    const what = [
      controls ? `${controls} control${controls > 1 ? "s" : ""}` : "",
      truths ? `${truths} true position${truths > 1 ? "s" : ""}` : "",
    ]
      .filter(Boolean)
      .join(" and ");
    const from = p.map.kind === "planar" ? `in ${p.map.units || "map units"}` : "in lon/lat";
    return (
      `The project has ${what} ${from}: on a ${next.kind} map they would be wrong points, not converted ones. ` +
      'Remove them first, or use "switch and remove them" (Ctrl+Z brings them back).'
    );
  }
  return undefined;
}

/**
 * Switch to `next`, removing the controls and clearing the targets' true positions on every strip
 * when the kind changes (the targets stay: their strip pixels still hold). Undoable like any
 * command; the person asks for it explicitly after mapSetupProblem has said what would go.
 */
export const switchMapClearing =
  (next: MapSetup): Command =>
  (p) => {
    if (p.map === next) return p;
    if (p.map.kind === next.kind) return { ...p, map: next };
    const strips = stripsOf(p).map((s) => ({
      ...s,
      controls: [],
      targets: s.targets.some((t) => t.truth) ? s.targets.map(({ truth: _t, ...rest }) => rest) : s.targets,
    }));
    return withStrips({ ...p, map: next }, strips, currentIndex(p));
  };

/** Which projection the geometry runs in, in words, for the setup panel and the diagnostics. */
export function projectionInUse(p: Project): string {
  const m = p.map;
  if (m.kind === "planar")
    return `planar: ${m.units || "map units"}, 1 unit = ${Number(m.kmPerUnit.toPrecision(6))} km`;
  if (m.crs.trim() !== "") {
    const def = resolveCrs(m.crs);
    if (def instanceof ProjectionsLoading) return `${m.crs.trim()} (checked once the projection library has loaded)`;
    return def instanceof Error ? `${m.crs.trim()}: ${def.message}` : `${m.crs.trim()} (${def})`;
  }
  const c = centreOf(allControls(p).map((x) => x.map));
  return c
    ? `local azimuthal equidistant centred on the controls' mean, lon ${c[0].toFixed(4)}, lat ${c[1].toFixed(4)} (metres)`
    : "local azimuthal equidistant, centred on the controls once there are some (metres)";
}
