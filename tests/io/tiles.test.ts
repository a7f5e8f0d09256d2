import { describe, expect, it } from "vitest";
import { dataUrlProblem, imageSrcProblem, validateTileUrl } from "../../src/io";

describe("validateTileUrl", () => {
  it("accepts XYZ templates over http(s), {s}, {r}, TMS {-y}, and no tiles at all", () => {
    for (const ok of [
      "",
      "https://tile.openstreetmap.org/{z}/{x}/{y}.png",
      "http://{s}.tiles.example/{z}/{x}/{y}{r}.png",
      "https://example.org/tms/{z}/{x}/{-y}.jpg",
    ]) {
      expect(validateTileUrl(ok)).toBeUndefined();
    }
  });
  it("refuses other schemes, missing and unknown placeholders, and unparseable URLs", () => {
    expect(validateTileUrl("file:///tiles/{z}/{x}/{y}.png")).toMatch(/should start with http:\/\/ or https:\/\//);
    expect(validateTileUrl("https://example.org/{x}/{y}.png")).toMatch(/lacks \{z\}/);
    expect(validateTileUrl("https://example.org/{z}/{x}/{y}.png?key={apikey}")).toMatch(/placeholder \{apikey\}/);
    expect(validateTileUrl("https://exa mple.org:99999/{z}/{x}/{y}")).toMatch(/not a well-formed URL/);
  });
});

describe("embedded images", () => {
  it("takes base64 image data: URLs, relative and http(s) sources; refuses scripts", () => {
    expect(dataUrlProblem("data:image/png;base64,iVBORw0KGgo=")).toBeUndefined();
    expect(dataUrlProblem("data:image/png;base64,iVBO*w0KGgo=")).toMatch(/not valid base64/);
    expect(dataUrlProblem("data:image/png,rawtext")).toMatch(/should be a data: URL of an image/);
    expect(imageSrcProblem("samples/chukchi/strip.png")).toBeUndefined();
    expect(imageSrcProblem("https://example.org/a.png")).toBeUndefined();
    expect(imageSrcProblem("javascript:alert(1)")).toMatch(/scheme/);
  });
});
