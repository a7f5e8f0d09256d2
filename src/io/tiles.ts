/**
 * Checks on a map's settings that a person types: the XYZ tile URL. (CRS text is checked by
 * `resolveCrs` in src/crs.) Pure: no network.
 */

/** Placeholders Leaflet's TileLayer fills in; any other `{name}` would be sent literally. */
const PLACEHOLDERS: ReadonlySet<string> = new Set(["z", "x", "y", "-y", "s", "r"]);

/**
 * The hosts the page takes http:// images from (index.html's Content-Security-Policy, img-src:
 * `http://localhost:*` and `http://127.0.0.1:*`): a tile server on the researcher's own computer.
 * Any other host must be https://. CSP host sources cannot name an IPv6 address, so [::1] is not one.
 */
export const LOCAL_HTTP_HOSTS: readonly string[] = ["localhost", "127.0.0.1"];

/**
 * Why the page would not show tiles from this template although it is well formed, or undefined
 * when it would: an http:// server other than LOCAL_HTTP_HOSTS (the browser refuses its images,
 * silently). Undefined too for a template that is not a URL at all: validateTileUrl says why.
 *
 * @example insecureTileProblem("http://tiles.example.org/{z}/{x}/{y}.png") // "tiles over http:// are shown only from ..."
 */
export function insecureTileProblem(url: string): string | undefined {
  let parsed: URL;
  try {
    parsed = new URL(url.trim().replace(/\{[^}]*\}/g, "0"));
  } catch {
    return undefined;
  }
  if (parsed.protocol !== "http:" || LOCAL_HTTP_HOSTS.includes(parsed.hostname)) return undefined;
  return (
    `tiles over http:// are shown only from this computer (http://localhost or http://127.0.0.1, any port); ` +
    `the page's security policy blocks images from ${parsed.hostname} over http://, so use its https:// address`
  );
}

/**
 * Why an XYZ tile URL template cannot be used, or undefined when it can. The empty string means
 * "no tiles" and is fine. A template is an http(s) URL with {z}, {x} and {y} (or {-y} for TMS).
 * This is the file format's rule: a project file with an http:// server elsewhere still opens
 * (its controls are not lost for it), and insecureTileProblem says why its tiles do not show.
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
  if (unknown !== undefined)
    return `the tile URL has a placeholder {${unknown}} that is not one of {z}, {x}, {y}, {-y}, {s}, {r}`;
  const missing = ["z", "x"].filter((n) => !names.includes(n));
  if (!names.includes("y") && !names.includes("-y")) missing.push("y");
  if (missing.length > 0)
    return `the tile URL lacks ${missing.map((n) => `{${n}}`).join(", ")} (an XYZ template looks like https://host/{z}/{x}/{y}.png)`;
  try {
    new URL(u.replace(/\{[^}]*\}/g, "0"));
  } catch {
    return "the tile URL is not a well-formed URL";
  }
  return undefined;
}
