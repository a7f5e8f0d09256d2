/** The help dialog (getting started, the keyboard shortcuts): fetched when first opened; ? opens and closes it. */
import { lazyPart, type Say } from "../lazy";

/** The dialog's module, fetched on first use. */
const helpPart = lazyPart("help", () => import("./shortcuts"));

/** The help dialog, made (and put in `root`) when it is first opened. */
export class HelpDialog {
  private dialog: HTMLDialogElement | undefined;

  /** `ended`: the app is gone, and a dialog fetched after it is not shown. */
  constructor(
    private readonly root: HTMLElement,
    private readonly say: Say,
    private readonly ended: AbortSignal,
  ) {}

  /** Is it open (it closes itself on Esc)? */
  get open(): boolean {
    return this.dialog?.open ?? false;
  }

  /** Open it, or close it when it is open. */
  toggle(): void {
    if (this.dialog?.open) return this.dialog.close();
    void helpPart(this.say).then((help) => {
      if (!help || this.ended.aborted) return;
      this.dialog ??= this.root.appendChild(help.shortcutsDialog());
      if (!this.dialog.open) this.dialog.showModal();
    });
  }

  close(): void {
    this.dialog?.close();
  }
}
