import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { dataUrlBytes, dataUrlProblem, toDataUrl } from "../../src/io";

describe("embedded images", () => {
  it("a PNG's bytes go to a data: URL and back unchanged, with their type", () => {
    // The first bytes of a PNG file and its IHDR chunk, then bytes above 127 (base64's harder half).
    const bytes = new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10, 0, 0, 0, 13, 73, 72, 68, 82, 255, 254, 128, 0]);
    const url = toDataUrl("image/png", bytes);
    expect(url).toBe(`data:image/png;base64,${Buffer.from(bytes).toString("base64")}`);
    expect(dataUrlProblem(url)).toBeUndefined();
    expect(dataUrlBytes(url)).toEqual({ type: "image/png", bytes });
  });

  it("round-trips any bytes, including more than one chunk of them", () => {
    fc.assert(
      fc.property(
        fc.uint8Array({ maxLength: 3000 }),
        fc.constantFrom("image/png", "image/tiff", "image/svg+xml"),
        (bytes, type) => {
          const back = dataUrlBytes(toDataUrl(type, bytes));
          expect(back.type).toBe(type);
          expect(back.bytes).toEqual(bytes);
        },
      ),
      { numRuns: 50 },
    );
    const big = new Uint8Array(100_000).map((_, i) => (i * 7919) & 255);
    expect(dataUrlBytes(toDataUrl("image/png", big)).bytes).toEqual(big);
  });

  it("refuses what is not an embedded image, saying why", () => {
    expect(() => dataUrlBytes("data:text/html;base64,PHNjcmlwdD4=")).toThrow(
      /the embedded image should be a data: URL of an image/,
    );
    expect(() => dataUrlBytes("data:image/png;base64,iVBO*w0KGgo=")).toThrow(/not valid base64/);
    expect(() => dataUrlBytes("https://example.org/a.png")).toThrow(Error);
  });
});
