/** A project file's images embedded as data: URLs, and moved into this browser's storage on opening. */
import { dataUrlBytes, toDataUrl } from "../../io";
import { imagesOf, type ImageRef, type Project } from "../../state";
import { sniffFormat } from "../image/sniff";
import { newImageKey, type ImageKeeper } from "../image/store";

/** An image ref (with whatever else it carries: a world file, bounds) with its source swapped: `src` or `key`, never both. */
const withSource = <T extends ImageRef>(ref: T, source: { src: string } | { key: string }): T => {
  const next: { -readonly [K in keyof ImageRef]?: ImageRef[K] } = { ...ref };
  delete next.src;
  delete next.key;
  return { ...next, ...source } as T;
};

/**
 * A project with the images kept in this browser embedded as data: URLs, so the file carries
 * them; and the names of those that could not be (not in this browser's storage).
 */
export async function embedImages(
  p: Project,
  keeper: ImageKeeper | undefined,
): Promise<{ project: Project; missing: string[] }> {
  let project = p;
  const missing: string[] = [];
  for (let at = 0; at < imagesOf(p).length; at++) {
    const slot = imagesOf(project)[at];
    if (!slot?.ref.key) continue;
    const blob = await keeper?.image(slot.ref.key);
    if (!blob) {
      missing.push(slot.ref.name);
      continue;
    }
    const bytes = new Uint8Array(await blob.arrayBuffer());
    const format = sniffFormat(bytes);
    project = slot.put(withSource(slot.ref, { src: toDataUrl(format ? `image/${format}` : blob.type, bytes) }));
  }
  return { project, missing };
}

/**
 * A project read from a file with its embedded images moved into this browser's storage (each
 * under a new key), so the autosave does not write megabytes of base64 after every edit. An
 * image the keeper refuses stays embedded (it still shows).
 */
export async function keepEmbedded(p: Project, keeper: ImageKeeper | undefined): Promise<Project> {
  if (!keeper) return p;
  let project = p;
  for (let at = 0; at < imagesOf(p).length; at++) {
    const slot = imagesOf(project)[at];
    if (!slot?.ref.src?.startsWith("data:")) continue;
    const { type, bytes } = dataUrlBytes(slot.ref.src);
    const key = newImageKey();
    if ((await keeper.keepImage(key, new Blob([bytes as Uint8Array<ArrayBuffer>], { type }))) === undefined)
      project = slot.put(withSource(slot.ref, { key }));
  }
  return project;
}
