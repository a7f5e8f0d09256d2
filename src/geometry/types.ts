/** A matched control: strip frame (S, t) and map frame (X, Y). */
export interface Control {
  readonly id: string;
  readonly S: number;
  readonly t: number;
  readonly X: number;
  readonly Y: number;
  /** Disabled controls are kept but take no part in the fit. Default true. */
  readonly enabled?: boolean;
}

/** A strip-frame point mapped to the map, flagged when it lies outside the controls' S range. */
export interface MapPoint {
  readonly X: number;
  readonly Y: number;
  readonly extrapolated: boolean;
}

/** A map point mapped back to the strip frame. */
export interface StripPoint {
  readonly S: number;
  readonly t: number;
  readonly extrapolated: boolean;
}

/**
 * What a fit tells a person about itself. `M` is the model's name and `D` its details: each
 * model names its own (`FlightpathDiagnostics`, `Ling1978Diagnostics`, ...), and `ModelDiagnostics`
 * (models.ts) tells them apart by `model`.
 */
export interface Diagnostics<M extends string = string, D extends object = object> {
  readonly model: M;
  /** Map units per strip cross-track unit. */
  readonly k: number;
  /** Condition number of the system solved, where there is one (1 when nothing is solved). */
  readonly condition: number;
  /** Plain sentences: extrapolation, ill-conditioning, disagreeing controls. */
  readonly warnings: readonly string[];
  /**
   * Plain sentences about the method rather than this fit, shown beside the warnings (the app's
   * diagnostics, the command line's stderr): that its result depends on the map's axes.
   */
  readonly notes?: readonly string[];
  /**
   * Set where the fit passes through every enabled control by construction, with as many free
   * parameters as the controls have coordinates, so that its residuals are zero however far off a
   * control is (cautions.ts, zeroResiduals): "fewest" at the fewest controls the model takes (no
   * control can be left out to check it), "every" where it passes through them however many there are.
   */
  readonly interpolates?: Interpolation;
  /** The model's own details (segments, estimated parameters), typed by the model. */
  readonly details: Readonly<D>;
}

/** How a fit comes to pass through every control (Diagnostics.interpolates). */
export type Interpolation = "fewest" | "every";

/**
 * A fitted mapping between the strip frame and the map frame. Immutable: fit once, evaluate
 * cheaply. The batch forms write into caller-owned arrays and allocate nothing per point.
 * `D` is the model's diagnostics, whose `model` is the transform's.
 */
export interface Transform<D extends Diagnostics = Diagnostics> {
  readonly model: D["model"];
  readonly diagnostics: D;
  /** Strip (S, t) -> map (X, Y). */
  toMap(S: number, t: number): MapPoint;
  /** Batch strip -> map. `flags[i]` is set to 1 where point i is extrapolated, else 0. */
  toMapInto(S: Float64Array, t: Float64Array, X: Float64Array, Y: Float64Array, flags?: Uint8Array): void;
  /** Map (X, Y) -> strip (S, t). */
  toImage(X: number, Y: number): StripPoint;
  /** Batch map -> strip. */
  toImageInto(X: Float64Array, Y: Float64Array, S: Float64Array, t: Float64Array, flags?: Uint8Array): void;
  /** The S range covered by the enabled controls. */
  readonly range: readonly [number, number];
}

/** Options every model accepts. */
export interface FitOptions {
  /** Cross-track scale: map units per strip unit. Models that estimate it treat this as fixed. */
  readonly k?: number;
  /**
   * The crab angle (radians, track minus heading: + when the track runs left of the heading), fixed
   * instead of estimated. Only flightpath has a crab; the other models leave it be.
   */
  readonly crab?: number;
}

/** A control set the model cannot use. `index` is the control's position in the input array. */
export class FitError extends Error {
  override readonly name = "FitError";
  constructor(
    message: string,
    readonly index?: number,
  ) {
    super(message);
  }
}
