import { MODELS, type Control } from "../geometry";
import type { Target } from "./sample";

/** What a person edits: the model, the controls and the targets. Immutable; see History. */
export interface Project {
  readonly model: string;
  readonly controls: readonly Control[];
  readonly targets: readonly Target[];
  /** km per map unit, for errors in km (the sample's map scale). */
  readonly kmPerUnit: number;
}

/** Which frame a control is moved in: the strip (S, t) or the map (X, Y). */
export type Frame = "strip" | "map";

function replaceControl(p: Project, id: string, change: (c: Control) => Control): Project {
  const i = p.controls.findIndex((c) => c.id === id);
  if (i < 0) return p;
  const controls = p.controls.slice();
  controls[i] = change(p.controls[i]!);
  return { ...p, controls };
}

/** Move control `id` to (a, b): (S, t) on the strip or (X, Y) on the map. */
export const moveControl = (id: string, frame: Frame, a: number, b: number) => (p: Project): Project =>
  replaceControl(p, id, (c) => (frame === "strip" ? { ...c, S: a, t: b } : { ...c, X: a, Y: b }));

/** Enable or disable control `id` (a disabled control stays, but takes no part in the fit). */
export const setEnabled = (id: string, enabled: boolean) => (p: Project): Project => {
  const c = p.controls.find((x) => x.id === id);
  if (!c || (c.enabled !== false) === enabled) return p;
  return replaceControl(p, id, (x) => ({ ...x, enabled }));
};

/** Choose the model by its name in MODELS; an unknown name changes nothing. */
export const setModel = (model: string) => (p: Project): Project =>
  p.model === model || !Object.hasOwn(MODELS, model) ? p : { ...p, model };

/** Replace the targets (e.g. from a file of points to project). */
export const setTargets = (targets: readonly Target[]) => (p: Project): Project => ({ ...p, targets });
