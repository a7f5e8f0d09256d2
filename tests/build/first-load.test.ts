import { gzipSync } from "node:zlib";
import { describe, expect, it } from "vitest";
import { build, type Rolldown } from "vite";
import { root } from "../cli/spawn";

/** DESIGN.md, Targets: at most 150 KB gzip of JavaScript on first load (kB of 1000 bytes, as Vite reports them). */
const FIRST_LOAD_GZIP_BYTES = 150_000;

/** What must not be in the first load: each is fetched on first use or beside what needs it (docs/performance.md, "First load"). */
const LAZY_MODULES: readonly RegExp[] = [
  /node_modules\/papaparse\//,
  /node_modules\/proj4\//,
  /src\/geometry\/compare\//,
  /src\/geometry\/ling1978\.ts$/,
  /src\/geometry\/similarity2\.ts$/,
  /src\/ui\/panels\/paper-tables\.ts$/,
  /src\/ui\/image\/placement-panel\.ts$/,
  /src\/ui\/tracks\/accept-floe\.ts$/,
  /src\/ui\/two-pass-sample\.ts$/,
  /src\/ui\/sample\.ts$/,
  /src\/ui\/data\/data-actions\.ts$/,
  /src\/ui\/data\/geotiff-dialog\.ts$/,
  /src\/ui\/data\/import-dialog\.ts$/,
  /src\/ui\/projects\/projects-dialog\.ts$/,
  /src\/ui\/projects\/new-project-dialog\.ts$/,
  /src\/ui\/tools\/shortcuts\.ts$/,
  /src\/ui\/tracks\/tracks-view\.ts$/,
  /src\/raster\//,
  /src\/geometry\/flightpath\/inverse/,
];

/** The app built as `npm run build` builds it (vite.config.ts), in memory. */
async function buildApp(): Promise<Rolldown.RolldownOutput> {
  const out = await build({ root, configFile: `${root}vite.config.ts`, logLevel: "silent", build: { write: false } });
  if (!Array.isArray(out)) return out as Rolldown.RolldownOutput;
  return out[0]!;
}

/** The files index.html loads before the app starts: its module script and its modulepreload links. */
function eagerFiles(html: string): string[] {
  const refs = [
    ...html.matchAll(/<script type="module"[^>]*\ssrc="\.\/([^"]+)"/g),
    ...html.matchAll(/<link rel="modulepreload"[^>]*\shref="\.\/([^"]+)"/g),
  ];
  return refs.map((m) => m[1]!);
}

/** The chunks `name` loads before it runs: itself and its static imports, and theirs. */
function staticClosure(chunks: ReadonlyMap<string, Rolldown.OutputChunk>, name: string, seen = new Set<string>()) {
  if (seen.has(name)) return seen;
  seen.add(name);
  for (const next of chunks.get(name)?.imports ?? []) staticClosure(chunks, next, seen);
  return seen;
}

describe("the first load (DESIGN.md, Targets: Bundle)", { timeout: 180_000 }, () => {
  it("is at most 150 KB gzip of JavaScript, with the lazy parts left out of it", async () => {
    const out = await buildApp();
    const chunks = new Map<string, Rolldown.OutputChunk>();
    for (const o of out.output) if (o.type === "chunk") chunks.set(o.fileName, o);
    const html = out.output.find((o) => o.type === "asset" && o.fileName === "index.html");
    expect(html).toBeDefined();
    const eager = eagerFiles(String((html as Rolldown.OutputAsset).source));
    // The page's own links are the entry chunk and its static imports: nothing more is fetched before it runs.
    const entry = [...chunks.values()].filter((c) => c.isEntry && eager.includes(c.fileName));
    expect(entry).toHaveLength(1);
    const closure = [...staticClosure(chunks, entry[0]!.fileName)];
    expect(new Set(eager)).toEqual(new Set(closure));
    const sizes = closure.map((f) => ({ file: f, gzip: gzipSync(chunks.get(f)!.code).length }));
    const total = sizes.reduce((s, f) => s + f.gzip, 0);
    console.log(`first load: ${(total / 1000).toFixed(1)} kB gzip in ${sizes.length} files`, sizes);
    expect(total).toBeLessThanOrEqual(FIRST_LOAD_GZIP_BYTES);
    const eagerModules = closure.flatMap((f) => chunks.get(f)!.moduleIds);
    for (const lazy of LAZY_MODULES) expect(eagerModules.filter((m) => lazy.test(m))).toEqual([]);
    // And each lazy part is in the build, fetched later: the list above names real files.
    const all = [...chunks.values()].flatMap((c) => c.moduleIds);
    for (const lazy of LAZY_MODULES)
      expect(
        all.some((m) => lazy.test(m)),
        String(lazy),
      ).toBe(true);
  });
});
