/**
 * The strips list: every strip of the project by name, the current one marked; choose, rename,
 * move up or down, delete (never the last) and add, each one undoable step through state's
 * strip commands. All text goes in through textContent.
 */
import {
  addStrip,
  chooseStrip,
  currentStripId,
  deleteStrip,
  moveStrip,
  renameStrip,
  stripIdOf,
  stripNameOf,
  stripNameProblem,
  stripsOf,
  type Command,
  type Project,
} from "../../state";
import { el } from "../dom";
import { stripColours } from "../overlay/strip-colours";
import "./strips.css";

export interface StripsHost {
  project(): Project;
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
  /** The current strip changed (point ids repeat across strips: the selection goes). */
  stripChanged(): void;
}

type Action = "choose" | "rename" | "up" | "down" | "delete";

/** A button of the list, its text and accessible name set as text. */
function button(action: Action | "add", text: string, label: string, strip?: string): HTMLButtonElement {
  const b = el("button", { type: "button", "data-action": action, "aria-label": label });
  if (strip !== undefined) b.dataset["strip"] = strip;
  b.textContent = text;
  return b;
}

export class StripsPanel {
  private readonly list = el("ol", { class: "unbend-strips-list" });
  private readonly add = button("add", "Add strip", "Add strip (an empty one)");
  readonly element = el(
    "section",
    { id: "strips-panel", class: "unbend-strips", "aria-labelledby": "strips-title" },
    el("h2", { id: "strips-title" }, "Strips"),
    this.list,
    this.add,
  );
  /** What the list shows (ids, names, the current one), so a redraw that changes none keeps it and its focus. */
  private shown = "";
  private current: string | undefined;
  /** The strip being renamed, if any. */
  private renaming: string | undefined;
  /** The button to focus once the list is rebuilt (the one pressed, where it still is). */
  private focus: { strip: string; action: Action } | { action: "add" } | undefined;

  constructor(private readonly host: StripsHost) {
    this.add.addEventListener("click", () => {
      this.focus = { action: "add" };
      this.host.run("add a strip", addStrip());
      this.host.say(`Added strip ${currentStripId(this.host.project())} and made it current; Ctrl+Z takes it back.`);
    });
  }

  /** Draw the list for `p` (rebuilt only when what it shows changed); says when the current strip changed. */
  render(p: Project): void {
    const strips = stripsOf(p).map((s) => ({ id: stripIdOf(s), name: stripNameOf(s) }));
    const current = currentStripId(p);
    if (this.current !== undefined && current !== this.current) this.host.stripChanged();
    this.current = current;
    const shown = JSON.stringify([strips, current, this.renaming]);
    if (shown === this.shown) return;
    this.shown = shown;
    // A rebuild keeps the focus on the button that had it (several steps can follow one press).
    const had = document.activeElement;
    if (!this.focus && had instanceof HTMLButtonElement && this.list.contains(had) && had.dataset["strip"])
      this.focus = { strip: had.dataset["strip"], action: had.dataset["action"] as Action };
    const colours = stripColours(strips.map((s) => s.id));
    this.list.replaceChildren(
      ...strips.map((s, i) => this.item(s.id, s.name, colours[i]!, s.id === current, i, strips.length)),
    );
    this.refocus();
  }

  private item(id: string, name: string, colour: string, current: boolean, i: number, n: number): HTMLLIElement {
    const li = el("li", current ? { class: "unbend-strip-current" } : {});
    if (this.renaming === id) {
      li.append(this.nameField(id, name));
      return li;
    }
    const choose = button("choose", name, current ? `${name} (current strip)` : `Show strip ${name}`, id);
    // The colour its footprint and legend box have on the map (decorative: the name says which strip).
    choose.prepend(el("span", { class: "unbend-strip-swatch", "aria-hidden": "true", style: `background: ${colour}` }));
    if (current) choose.setAttribute("aria-current", "true");
    const up = button("up", "↑", `Move ${name} up`, id),
      down = button("down", "↓", `Move ${name} down`, id),
      del = button("delete", "✕", `Delete ${name}`, id);
    up.disabled = i === 0;
    down.disabled = i === n - 1;
    del.disabled = n === 1;
    if (n === 1) del.title = "A project keeps one strip at least";
    choose.addEventListener("click", () => this.act(id, "choose", `show strip ${name}`, chooseStrip(id)));
    up.addEventListener("click", () => this.act(id, "up", `move strip ${name} up`, moveStrip(id, i - 1)));
    down.addEventListener("click", () => this.act(id, "down", `move strip ${name} down`, moveStrip(id, i + 1)));
    del.addEventListener("click", () => this.remove(id, name));
    const rename = button("rename", "Rename", `Rename ${name}`, id);
    rename.addEventListener("click", () => {
      this.renaming = id;
      this.render(this.host.project());
    });
    li.append(choose, rename, up, down, del);
    return li;
  }

  /** The name's field while renaming: Enter renames (checked by stripNameProblem), Esc leaves it. */
  private nameField(id: string, name: string): HTMLInputElement {
    const input = el("input", { type: "text", "aria-label": `New name of strip ${name}`, "data-strip": id });
    input.value = name;
    const done = () => {
      this.renaming = undefined;
      this.focus = { strip: id, action: "rename" };
    };
    input.addEventListener("keydown", (e) => {
      if (e.key === "Escape") {
        e.preventDefault();
        e.stopPropagation();
        done();
        this.render(this.host.project());
      } else if (e.key === "Enter") {
        // Not on to the button that takes the focus (Enter's keypress would press it).
        e.preventDefault();
        const why = stripNameProblem(input.value);
        if (why) return this.host.say(`Not renamed: ${why}.`, true);
        done();
        this.host.run(`rename strip ${name} to ${input.value.trim() || id}`, renameStrip(id, input.value));
        this.render(this.host.project());
      }
    });
    queueMicrotask(() => input.focus());
    return input;
  }

  private act(id: string, action: Action, label: string, command: Command): void {
    this.focus = { strip: id, action };
    this.host.run(label, command);
  }

  private remove(id: string, name: string): void {
    const p = this.host.project();
    if (stripsOf(p).length === 1) return this.host.say("A project keeps one strip at least: not deleted.", true);
    this.focus = { action: "add" };
    this.host.run(`delete strip ${name}`, deleteStrip(id));
    this.host.say(`Deleted strip ${name} with its points; Ctrl+Z brings it back.`);
  }

  /** Focus the button pressed again (or its neighbour's when it is disabled now). */
  private refocus(): void {
    const f = this.focus;
    if (!f) return;
    this.focus = undefined;
    const b =
      f.action === "add"
        ? this.add
        : this.list.querySelector<HTMLButtonElement>(
            `button[data-strip="${CSS.escape(f.strip)}"][data-action="${f.action}"]`,
          );
    if (b && !b.disabled) b.focus();
    else
      this.list
        .querySelector<HTMLButtonElement>(
          `button[data-strip="${CSS.escape(f.action === "add" ? "" : f.strip)}"][data-action="choose"]`,
        )
        ?.focus();
  }
}
