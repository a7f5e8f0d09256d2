/** One undoable step: the state before and after, and what a person would call it. */
export interface Step<T> {
  readonly label: string;
  readonly before: T;
  readonly after: T;
  /** Steps run with the same `merge` one after another are one step (see History.run). */
  readonly merge?: string;
}

/**
 * How many steps undo can go back. Snapshots share everything a step did not change, so a step
 * costs little more than what it changed; 500 covers a long session of drags (at least 200 asked)
 * while keeping a runaway script from holding every state it ever made.
 */
export const HISTORY_LIMIT = 500;

/**
 * An undo/redo stack over immutable snapshots, at most `limit` steps deep (the oldest go first). A command is a pure function of the current
 * state; undo puts back the exact earlier snapshot, so everything computed from it comes back
 * bit for bit.
 */
export class History<T> {
  private past: Step<T>[] = [];
  private future: Step<T>[] = [];
  private listeners: ((state: T, step: Step<T> | undefined) => void)[] = [];

  constructor(
    private state: T,
    readonly limit = HISTORY_LIMIT,
  ) {
    if (!(limit >= 1) || !Number.isInteger(limit))
      throw new RangeError(`a history limit must be a whole number of at least 1, not ${limit}`);
  }

  get current(): T {
    return this.state;
  }
  get canUndo(): boolean {
    return this.past.length > 0;
  }
  get canRedo(): boolean {
    return this.future.length > 0;
  }
  /** The label of the step undo would revert, if any. */
  get undoLabel(): string | undefined {
    return this.past.at(-1)?.label;
  }
  get redoLabel(): string | undefined {
    return this.future.at(-1)?.label;
  }

  /**
   * Apply a command; a command that returns the same state is not recorded. With `merge`, a
   * command run right after another step of the same `merge` (nothing undone in between) joins
   * it: one undo goes back past both (the model switched several times in a row).
   */
  run(label: string, command: (state: T) => T, merge?: string): void {
    const after = command(this.state);
    if (after === this.state) return;
    const last = this.past.at(-1);
    const joins = merge !== undefined && last?.merge === merge && this.future.length === 0;
    const step: Step<T> = { label, before: joins ? last.before : this.state, after, ...(merge ? { merge } : {}) };
    if (joins) this.past.pop();
    this.past.push(step);
    if (this.past.length > this.limit) this.past.shift();
    this.future = [];
    this.state = after;
    this.emit(step);
  }

  /**
   * Put `state` in place of the current one without a step, as if it had been there from the
   * start: only while there is nothing to undo or redo (a sample becoming a person's own copy).
   * Listeners hear of it with no step.
   */
  rebase(state: T): void {
    if (this.past.length > 0 || this.future.length > 0)
      throw new Error("a history with steps cannot be rebased: undo would reach a state that never was");
    if (state === this.state) return;
    this.state = state;
    for (const l of this.listeners) l(this.state, undefined);
  }

  undo(): void {
    const step = this.past.pop();
    if (!step) return;
    this.future.push(step);
    this.state = step.before;
    this.emit(step);
  }

  redo(): void {
    const step = this.future.pop();
    if (!step) return;
    this.past.push(step);
    this.state = step.after;
    this.emit(step);
  }

  /** Called after every change; returns a function that unsubscribes. */
  subscribe(listener: (state: T, step: Step<T> | undefined) => void): () => void {
    this.listeners.push(listener);
    return () => {
      this.listeners = this.listeners.filter((l) => l !== listener);
    };
  }

  private emit(step: Step<T>): void {
    for (const l of this.listeners) l(this.state, step);
  }
}
