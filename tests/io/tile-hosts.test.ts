import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { insecureTileProblem, LOCAL_HTTP_HOSTS, validateTileUrl } from "../../src/io";
import { OSM_TILES, readProject, tileUrlProblem, writeProject, type Project } from "../../src/state";
import { readLing1978 } from "../../src/ui/sample";

const ling = readLing1978(
  readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;

/** The sources index.html's Content-Security-Policy allows images from. */
function imgSources(): string[] {
  const html = readFileSync(new URL("../../index.html", import.meta.url), "utf8");
  const csp = /http-equiv="Content-Security-Policy"\s+content="([^"]*)"/.exec(html)?.[1];
  if (csp === undefined) throw new Error("index.html has no Content-Security-Policy meta tag");
  const directive = csp
    .split(";")
    .map((d) => d.trim().split(/\s+/))
    .find((d) => d[0] === "img-src");
  if (!directive) throw new Error("the CSP has no img-src");
  return directive.slice(1);
}

describe("http:// tiles", () => {
  it("are fine from this computer, at any port, as the page's CSP allows", () => {
    for (const ok of [
      "http://localhost:8080/{z}/{x}/{y}.png",
      "http://127.0.0.1/tiles/{z}/{x}/{y}.png",
      "http://LOCALHOST:3000/{z}/{x}/{y}.png",
    ]) {
      expect(insecureTileProblem(ok)).toBeUndefined();
      expect(tileUrlProblem(ok)).toBeUndefined();
    }
    expect(insecureTileProblem(OSM_TILES.url)).toBeUndefined();
  });
  it("from any other host are refused as typed, saying https is needed except on localhost", () => {
    for (const [url, host] of [
      ["http://tiles.example.org/{z}/{x}/{y}.png", "tiles.example.org"],
      ["http://192.168.1.5:8080/{z}/{x}/{y}.png", "192.168.1.5"],
      ["http://{s}.localhost/{z}/{x}/{y}.png", "0.localhost"],
      ["http://[::1]:8080/{z}/{x}/{y}.png", "[::1]"],
    ] as const) {
      const why = tileUrlProblem(url);
      expect(why).toBe(insecureTileProblem(url));
      expect(why).toContain(`blocks images from ${host} over http://`);
      expect(why).toMatch(/https:\/\//);
      expect(why).toMatch(/localhost/);
    }
  });
  it("leave the other refusals to the format check", () => {
    expect(insecureTileProblem("not a url {z}{x}{y}")).toBeUndefined();
    expect(insecureTileProblem("")).toBeUndefined();
    expect(tileUrlProblem("ftp://example.org/{z}/{x}/{y}.png")).toMatch(/should start with http:\/\/ or https:\/\//);
  });
  it("in a project file still open (the controls are not lost), so the map can say why they do not show", () => {
    const url = "http://tiles.example.org/{z}/{x}/{y}.png";
    expect(validateTileUrl(url)).toBeUndefined();
    const p: Project = {
      ...ling,
      controls: [],
      targets: [],
      map: { kind: "geographic", crs: "", tiles: { url, attribution: "" } },
    };
    expect(readProject(writeProject(p)).map).toEqual(p.map);
  });
  it("are allowed by index.html's CSP exactly from LOCAL_HTTP_HOSTS", () => {
    const sources = imgSources();
    for (const host of LOCAL_HTTP_HOSTS) expect(sources).toContain(`http://${host}:*`);
    expect(sources.filter((s) => /^http:/i.test(s)).sort()).toEqual(
      LOCAL_HTTP_HOSTS.map((h) => `http://${h}:*`).sort(),
    );
    expect(sources).toContain("https:");
  });
});
