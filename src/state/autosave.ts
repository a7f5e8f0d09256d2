import type { Project } from "./project";
import { readProject, writeProject } from "./project-file";

/** Where the project opened from a sample (by the sample's name) is saved in localStorage. */
export const autosaveKey = (sample: string) => `unbend:project:${sample}`;

/** Read a saved project: undefined when there is none, an Error when there is one that cannot be used. */
export function loadSaved(storage: Storage, key: string): Project | Error | undefined {
  let text: string | null;
  try {
    text = storage.getItem(key);
  } catch {
    return undefined; // storage refused (private mode): start from the sample
  }
  if (text === null) return undefined;
  try {
    return readProject(text);
  } catch (e) {
    return e instanceof Error ? e : new Error(String(e));
  }
}

/** Save, quietly giving up when storage refuses (the app works without it); true when saved. */
export function save(storage: Storage, key: string, project: Project): boolean {
  try {
    storage.setItem(key, writeProject(project));
    return true;
  } catch {
    return false;
  }
}
