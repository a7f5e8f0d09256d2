import { el } from "./dom";

/** The status line under the header (#tool-status, read out politely): what the app did, or refused and why. */
export class StatusLine {
  readonly element = el("p", { id: "tool-status", "aria-live": "polite" });

  /** `wentRight` runs whenever something is said that is no problem (an error left over a pane goes). */
  constructor(private readonly wentRight: () => void) {}

  say(text: string, problem = false): void {
    this.element.textContent = text;
    this.element.classList.toggle("unbend-error", problem);
    if (!problem) this.wentRight();
  }

  /** Put `instead` in place of `text` if the line still says `text` (nothing said since). */
  takeBack(text: string, instead: string): void {
    if (this.element.textContent !== text) return;
    this.element.textContent = instead;
    this.element.classList.remove("unbend-error");
  }
}
