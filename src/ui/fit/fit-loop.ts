/** The fit loop: the quick fit on every edit, the full fit in a worker, stale answers dropped. */
import type { FlightpathOptions } from "../../geometry";
import type { MapCoord } from "../../crs";
import { currentStripId, moveControl, sameMapFrame, stripsOf, stripIdOf, type Frame, type Project } from "../../state";
import type { Pixel } from "../../strip";
import {
  choicesOf,
  fitOptions,
  refitsItself,
  refused,
  sameChoices,
  solve,
  type FitChoices,
  type Outcome,
  type Solution,
} from "./fitting";
import { fullFit, type FitReply } from "./full-fit";
import { LatestWorker } from "./latest-worker";

/** Draw timings kept for inspection. */
const DRAW_TIMES_KEPT = 256;

/** What the fit loop draws with and reads from. */
export interface FitLoopHost {
  /** The project as it stands (a drag frame and the full fit's answer are for it). */
  project(): Project;
  /** Draw a project: `outcome` is its fit, `solution` what is drawn (the last good fit when this one was refused). */
  draw(project: Project, outcome: Outcome, solution: Solution | undefined): void;
  /** A fit checked in full (leave-one-out figures included), and the options it was made with: the model comparison follows it. */
  checked(solution: Solution, options: FlightpathOptions): void;
}

/** A strip's last full fit's choices, and the flight line and map setup they were made on. */
interface Held {
  readonly choices: FitChoices;
  readonly line: Project["strip"]["line"];
  readonly map: Project["map"];
}

/** Is `b` `a` under another name, every other part the same object? */
function renamedOnly(a: Project, b: Project): boolean {
  const keys = new Set([...Object.keys(a), ...Object.keys(b)] as (keyof Project)[]);
  return a.name !== b.name && [...keys].every((k) => k === "name" || a[k] === b[k]);
}

/**
 * The fits behind every drawing. An edit is drawn at once from a quick fit on this thread; for a
 * model that refits itself (flightpath) the quick fit takes the last full fit's choices where they
 * were made for this strip (heldChoices), and the full fit (leave-one-out, smoothing) runs in the
 * fit worker, where only the latest edit's answer is taken. That answer brings the leave-one-out
 * figures, and a refit if its choices changed. A drag refits live, once a frame, with the held
 * choices (so the path model does not flip mid-drag) unless the fit strays from the full fit's k
 * and crab with them (fitting.ts, strayed): then the rest of the drag fits without them. It
 * ignores the full fit's answers until its drop, which is an edit and asks again.
 */
export class FitLoop {
  /** Milliseconds per refit-and-redraw, the latest last, at most DRAW_TIMES_KEPT (for the frame budget). */
  readonly drawTimes: number[] = [];
  /** The latest fit that was not refused. */
  private good: Solution | undefined;
  /** The latest fit drawn, refused or not. */
  private outcome: Outcome | undefined;
  /**
   * Each strip's last full fit's choices, by strip id: quick fits made with them are the full fit.
   * Kept per strip, so a switch to another strip and back keeps them; a deleted strip's go.
   */
  private readonly held = new Map<string, Held>();
  /** A control is being dragged (between its first move and its drop). */
  private dragged = false;
  /**
   * This drag's quick fit strayed from the full fit's choices: its later frames fit once, without
   * them, rather than with them first and then again (2-10 ms a frame on the Chukchi sample).
   */
  private strayedDrag = false;
  /** The latest drag position not yet drawn; drawn once per animation frame. */
  private pendingDrag: { id: string; frame: Frame; at: Pixel | MapCoord } | undefined;
  /** The full fits, in a worker; only the latest edit's answer is taken. */
  private readonly worker = new LatestWorker<Project, FitReply>(
    () => new Worker(new URL("./fit-worker.ts", import.meta.url), { type: "module" }),
    fullFit,
    (reply, asked) => this.onFullFit(reply, asked),
  );

  constructor(private readonly host: FitLoopHost) {}

  /** The latest fit that was not refused (what the tools predict with and the exports write). */
  get lastGood(): Solution | undefined {
    return this.good;
  }

  /** The latest fit drawn, refused or not; undefined before the first. */
  get lastOutcome(): Outcome | undefined {
    return this.outcome;
  }

  /** Whether a control is being dragged. */
  get dragging(): boolean {
    return this.dragged;
  }

  /** Whether this drag has left the full fit's choices (its quick fit strayed from them). */
  get leftChoices(): boolean {
    return this.strayedDrag;
  }

  /**
   * The map setup changed: a fit in another map frame's coordinates must not stand in for this
   * one's. An edit the frame does not read (tiles, a map image, the unit's name) keeps it (sameMapFrame).
   */
  newMap(map: Project["map"]): void {
    if (this.good && !sameMapFrame(this.good.project.map, map)) this.good = undefined;
  }

  /**
   * Refit and redraw after an edit; a refused fit shows its message and keeps the last good
   * drawing. A model that refits itself is drawn from a quick fit and sent to the fit worker; any
   * other is fitted in full here.
   */
  update(project: Project): void {
    const started = performance.now();
    this.forgetGoneStrips(project);
    // A rename changes nothing a fit reads: the fit drawn (leave-one-out and all) stands for the renamed project.
    const last = this.outcome;
    if (last?.ok && last.solution === this.good && renamedOnly(last.solution.project, project)) {
      this.good = { ...last.solution, project };
      this.show(project, { ok: true, solution: this.good }, started);
      return;
    }
    const full = !refitsItself(project.model);
    const outcome = solve(project, !full, this.heldChoices(project));
    if (outcome.ok) this.good = outcome.solution;
    this.show(project, outcome, started);
    if (!full) {
      this.worker.ask(project);
      return;
    }
    // A full fit still on its way is for another model: its answer must not describe this one.
    this.worker.cancel();
    if (outcome.ok) this.host.checked(outcome.solution, fitOptions(project, undefined));
  }

  /** While dragging, refit and redraw live (at most once a frame) without touching the history. */
  drag(id: string, frame: Frame, at: Pixel | MapCoord): void {
    const first = this.pendingDrag === undefined;
    this.dragged = true;
    this.pendingDrag = { id, frame, at };
    if (!first) return;
    requestAnimationFrame(() => {
      const d = this.pendingDrag;
      if (!d) return; // dropped meanwhile: the command has drawn it
      this.pendingDrag = undefined;
      const started = performance.now();
      const project = moveControl(d.id, d.frame, d.at)(this.host.project());
      const choices = this.strayedDrag ? undefined : this.heldChoices(project);
      this.show(
        project,
        solve(project, true, choices, () => (this.strayedDrag = true)),
        started,
      );
    });
  }

  /** Stop for good (the app is destroyed): the fit worker ends, and no drag frame or full fit is drawn after this. */
  stop(): void {
    this.worker.stop();
    this.drop();
  }

  /** The drag is over: no frame of it is drawn after this (the drop's command draws it). */
  drop(): void {
    this.pendingDrag = undefined;
    this.dragged = false;
    this.strayedDrag = false;
  }

  /** Draw a project with a fit, or with the last good fit when this one was refused. */
  draw(project: Project, outcome: Outcome): void {
    this.outcome = outcome;
    this.host.draw(project, outcome, outcome.ok ? outcome.solution : this.good);
  }

  /** Draw the project again with the latest fit, if there is one (the selection changed). */
  redraw(): void {
    if (this.outcome) this.draw(this.host.project(), this.outcome);
  }

  /**
   * This strip's last full fit's choices where they were made on its flight line and map frame: a
   * line drawn anew or another map frame (another project opened) says nothing of them, nor does
   * another strip (its k, crab, smoothing and picking noise), so its first quick fit chooses
   * afresh, as a first load does. A map setup edit the frame does not read (tiles, a map image,
   * the unit's name) keeps them (sameMapFrame).
   */
  private heldChoices(project: Project): FitChoices | undefined {
    const h = this.held.get(currentStripId(project));
    return h && h.line === project.strip.line && sameMapFrame(h.map, project.map) ? h.choices : undefined;
  }

  /** A strip deleted is gone with its choices: a new strip given its id chooses afresh. */
  private forgetGoneStrips(project: Project): void {
    if (this.held.size === 0) return;
    const ids = new Set(stripsOf(project).map(stripIdOf));
    for (const id of this.held.keys()) if (!ids.has(id)) this.held.delete(id);
  }

  /** The full fit of `asked` arrived: refit with its choices where they changed, show its diagnostics. */
  private onFullFit(reply: FitReply, asked: Project): void {
    // A drag is on: its drop asks again.
    if (this.dragged) return;
    const project = this.host.project();
    // An answer for another project (renamed only, it still stands) or another model is not this fit's.
    if ((asked !== project && !renamedOnly(asked, project)) || (reply.ok && reply.diagnostics.model !== project.model))
      return;
    if (!reply.ok) {
      this.show(project, refused(project, reply.message));
      return;
    }
    const choices = choicesOf(reply.diagnostics);
    let outcome = this.outcome;
    if (!sameChoices(choices, this.heldChoices(project)) || !outcome?.ok || outcome.solution.project !== project) {
      if (choices) this.held.set(currentStripId(project), { choices, line: project.strip.line, map: project.map });
      else this.held.delete(currentStripId(project));
      outcome = solve(project, true, choices);
    }
    if (!outcome.ok) {
      this.show(project, outcome);
      return;
    }
    const solution: Solution = { ...outcome.solution, diagnostics: reply.diagnostics, checked: true };
    this.good = solution;
    this.show(project, { ok: true, solution });
    this.host.checked(solution, fitOptions(project, choices));
  }

  /** Draw, and keep how long the fit and the drawing took. */
  private show(project: Project, outcome: Outcome, started = performance.now()): void {
    this.draw(project, outcome);
    this.drawTimes.push(performance.now() - started);
    if (this.drawTimes.length > DRAW_TIMES_KEPT) this.drawTimes.shift();
  }
}
