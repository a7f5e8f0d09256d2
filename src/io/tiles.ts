/**
 * Checks on a map's settings that a person types: the XYZ tile URL. (CRS text is checked by
 * `resolveCrs` in src/crs.) Pure: no network.
 */

/** Placeholders Leaflet's TileLayer fills in; any other `{name}` would be sent literally. */
const PLACEHOLDERS: ReadonlySet<string> = new Set(["z", "x", "y", "-y", "s", "r"]);

/**
 * Why an XYZ tile URL template cannot be used, or undefined when it can. The empty string means
 * "no tiles" and is fine. A template is an http(s) URL with {z}, {x} and {y} (or {-y} for TMS).
 *
 * @example validateTileUrl("https://tile.openstreetmap.org/{z}/{x}/{y}.png") // undefined
 */
export function validateTileUrl(url: string): string | undefined {
  const u = url.trim();
  if (u === "") return undefined;
  if (u.length > 2000) return "the tile URL is longer than 2000 characters";
  if (!/^https?:\/\//i.test(u)) return `the tile URL should start with http:// or https:// (got '${u.slice(0, 40)}')`;
  const names = [...u.matchAll(/\{([^}]*)\}/g)].map((m) => m[1]!);
  const unknown = names.find((n) => !PLACEHOLDERS.has(n));
  if (unknown !== undefined) return `the tile URL has a placeholder {${unknown}} that is not one of {z}, {x}, {y}, {-y}, {s}, {r}`;
  const missing = ["z", "x"].filter((n) => !names.includes(n));
  if (!names.includes("y") && !names.includes("-y")) missing.push("y");
  if (missing.length > 0) return `the tile URL lacks ${missing.map((n) => `{${n}}`).join(", ")} (an XYZ template looks like https://host/{z}/{x}/{y}.png)`;
  try {
    new URL(u.replace(/\{[^}]*\}/g, "0"));
  } catch {
    return "the tile URL is not a well-formed URL";
  }
  return undefined;
}
