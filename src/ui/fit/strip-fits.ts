/**
 * Every strip's own fit, for the tracks and for the strips drawn on the map (the current one's
 * drawing has the fit loop's): made once per strip, as `unbend tracks` fits it, and kept while
 * what it reads is the same.
 */
import { fitModel, givenOptions, type Control, type Given, type Transform } from "../../geometry";

interface Kept {
  readonly model: string;
  readonly given: Given;
  /** The controls fitted, in S, t and planar X, Y: a new flight line or map frame moves them without a new controls array. */
  readonly controls: readonly Control[];
  /** The fit, or its refusal (thrown again, not fitted again). */
  readonly fit: Transform | Error;
}

const sameControls = (a: readonly Control[], b: readonly Control[]): boolean =>
  a.length === b.length &&
  a.every((c, i) => {
    const d = b[i]!;
    return c.id === d.id && c.S === d.S && c.t === d.t && c.X === d.X && c.Y === d.Y && c.enabled === d.enabled;
  });

/** What `make` returns, or the Error it throws. */
function attempt<T>(make: () => T): T | Error {
  try {
    return make();
  } catch (e) {
    return e instanceof Error ? e : new Error(String(e));
  }
}

/** The fits of a project's strips, each kept by its strip's controls array (the project is immutable). */
export class StripFits {
  private readonly kept = new WeakMap<object, Kept>();
  /** How many fits were made (a test's count: a drag refits no other strip). */
  made = 0;

  /**
   * The fit of the strip whose controls array is `key`, through `controls` (its controls in S, t
   * and planar X, Y) with `model` and the k and crab it gives: the one kept when all of them are the
   * same, else a new one. Throws the fit's error (a FitError for a refused control set), kept as the
   * fit would be.
   */
  fit(key: object, controls: readonly Control[], model: string, given: Given): Transform {
    let was = this.kept.get(key);
    const same = was && was.given.k === given.k && was.given.crabDegrees === given.crabDegrees;
    if (!was || !same || was.model !== model || !sameControls(was.controls, controls)) {
      this.made++;
      was = { model, given, controls, fit: attempt(() => fitModel(model, controls, givenOptions(given))) };
      this.kept.set(key, was);
    }
    if (was.fit instanceof Error) throw was.fit;
    return was.fit;
  }
}
