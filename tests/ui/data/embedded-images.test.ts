import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { dataUrlBytes } from "../../../src/io";
import {
  addStrip,
  chooseStrip,
  currentStrip,
  currentStripId,
  readProject,
  stripsOf,
  writeProject,
  type Project,
} from "../../../src/state";
import { embedImages, keepEmbedded } from "../../../src/ui/data/embedded-images";
import type { ImageKeeper } from "../../../src/ui/image/store";
import { readLing1978 } from "../../../src/ui/sample";

const ling = readLing1978(
  readFileSync(new URL("../../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;
const PNG = new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10, 1, 2, 3, 250]);
const TIFF = new Uint8Array([0x49, 0x49, 0x2a, 0x00, 8, 0, 0, 0, 9]);

/** A keeper in memory; `full` refuses every image as a full storage does. */
class MemoryKeeper implements ImageKeeper {
  readonly blobs = new Map<string, Blob>();
  full = false;
  async keepImage(key: string, blob: Blob) {
    if (this.full) return new DOMException("full", "QuotaExceededError");
    this.blobs.set(key, blob);
    return undefined;
  }
  async image(key: string) {
    return this.blobs.get(key);
  }
}

const planar = (strip: Project["strip"]["image"], map: { key?: string; src?: string }): Project => ({
  ...ling,
  strip: { ...ling.strip, ...(strip ? { image: strip } : {}) },
  map: {
    kind: "planar",
    kmPerUnit: 1,
    units: "km",
    image: { name: "map.tif", width: 3, height: 2, world: [1, 0, 0, -1, 0, 0], ...map },
  },
});

describe("images carried in project files", () => {
  it("embedding puts each kept image in the file, by its bytes' format; the file reads back with them", async () => {
    const keeper = new MemoryKeeper();
    keeper.blobs.set("img-s", new Blob([PNG])); // no type: told by the bytes
    keeper.blobs.set("img-m", new Blob([TIFF], { type: "image/tiff" }));
    const p = planar({ name: "strip.png", width: 4, height: 2, key: "img-s" }, { key: "img-m" });
    const { project, missing } = await embedImages(p, keeper);
    expect(missing).toEqual([]);
    const back = readProject(writeProject(project));
    expect(back.strip.image).toEqual({
      name: "strip.png",
      width: 4,
      height: 2,
      src: expect.stringMatching(/^data:image\/png;base64,/),
    });
    expect(dataUrlBytes(back.strip.image!.src!).bytes).toEqual(PNG);
    const m = back.map.kind === "planar" ? back.map.image : undefined;
    expect(m?.world).toEqual([1, 0, 0, -1, 0, 0]);
    expect(m?.key).toBeUndefined();
    expect(dataUrlBytes(m!.src!)).toEqual({ type: "image/tiff", bytes: TIFF });
    // The project itself is not changed.
    expect(p.strip.image?.key).toBe("img-s");
  });

  it("an image not in this browser is named as missing and left as a reference", async () => {
    const { project, missing } = await embedImages(
      planar({ name: "gone.png", width: 1, height: 1, key: "img-gone" }, { src: "samples/x.png" }),
      new MemoryKeeper(),
    );
    expect(missing).toEqual(["gone.png"]);
    expect(project.strip.image?.key).toBe("img-gone");
    expect(project.map.kind === "planar" && project.map.image?.src).toBe("samples/x.png");
  });

  it("opening a file with embedded images moves them into the browser's storage under new keys, bytes unchanged", async () => {
    const keeper = new MemoryKeeper();
    keeper.blobs.set("img-s", new Blob([PNG], { type: "image/png" }));
    const file = (
      await embedImages(
        planar({ name: "strip.png", width: 4, height: 2, key: "img-s" }, { src: "samples/x.png" }),
        keeper,
      )
    ).project;
    const fresh = new MemoryKeeper();
    const opened = await keepEmbedded(readProject(writeProject(file)), fresh);
    const key = opened.strip.image?.key;
    expect(key).toMatch(/^img-/);
    expect(opened.strip.image?.src).toBeUndefined();
    expect(new Uint8Array(await fresh.blobs.get(key!)!.arrayBuffer())).toEqual(PNG);
    // A bundled (relative) src stays as it is.
    expect(opened.map.kind === "planar" && opened.map.image?.src).toBe("samples/x.png");
    // Storage refusing: the image stays embedded, so it still shows.
    fresh.full = true;
    const kept = await keepEmbedded(file, fresh);
    expect(kept.strip.image?.src).toBe(file.strip.image?.src);
    expect(await keepEmbedded(file, undefined)).toBe(file);
  });

  it("every strip's image goes into the file and back into storage, not only the strip shown", async () => {
    const keeper = new MemoryKeeper();
    keeper.blobs.set("img-s", new Blob([PNG], { type: "image/png" }));
    keeper.blobs.set("img-2", new Blob([TIFF], { type: "image/tiff" }));
    keeper.blobs.set("img-m", new Blob([TIFF], { type: "image/tiff" }));
    const first = planar({ name: "strip.png", width: 4, height: 2, key: "img-s" }, { key: "img-m" });
    const two = addStrip({
      ...currentStrip(first),
      strip: { ...first.strip, image: { name: "second.tif", width: 4, height: 2, key: "img-2" } },
    })(first);
    const { project, missing } = await embedImages(chooseStrip("S1")(two), keeper);
    expect(missing).toEqual([]);
    const back = readProject(writeProject(project));
    const [a, b] = stripsOf(back).map((s) => s.strip.image!);
    expect(dataUrlBytes(a!.src!).bytes).toEqual(PNG);
    expect(dataUrlBytes(b!.src!)).toEqual({ type: "image/tiff", bytes: TIFF });
    const fresh = new MemoryKeeper();
    const opened = await keepEmbedded(back, fresh);
    const keys = stripsOf(opened).map((s) => s.strip.image!.key!);
    expect(keys.every((k) => /^img-/.test(k))).toBe(true);
    expect(stripsOf(opened).every((s) => s.strip.image!.src === undefined)).toBe(true);
    expect(new Uint8Array(await fresh.blobs.get(keys[1]!)!.arrayBuffer())).toEqual(TIFF);
    expect(fresh.blobs.size).toBe(3);
    expect(currentStripId(opened)).toBe("S1");
  });
});
