/** Named tolerances and caps for the comparison methods. Each says why it has its value. */

/**
 * Warn above this 2-norm condition number of a least-squares design (inputs centred and
 * isotropically scaled). Map picks are good to about 1e-3 of the control set's extent; beyond
 * 1e3 that noise can grow to the size of the fitted coefficients. Measured on 12 controls
 * spread in 2-D: helmert 1, affine 2.2, quadratic 8.1, cubic 37-190, derenyi1974 5.5; on
 * Table 1's five: derenyi1974 3.7e3, leberl1972 1.5e4.
 */
export const ILL_CONDITIONED = 1e3;

/**
 * Warn above this condition number of the thin-plate spline's interpolation matrix. It grows
 * with the number and closeness of controls however well they spread (measured: 2e2-2e3 for
 * 12-16 controls, 1e4-2e5 for 30-100, 1e6 for 200), so the least-squares threshold does not
 * apply; beyond 1e8 half of double precision's 16 digits are gone.
 */
export const TPS_ILL_CONDITIONED = 1e8;

/**
 * Singular values below this fraction of the largest count as zero (rank-deficient, refused):
 * they are at the level of double rounding (~1e-16) amplified by the solve, not information.
 */
export const RANK_RCOND = 1e-12;

/** Cap on one-sided Jacobi sweeps; convergence is quadratic, 6-10 sweeps are typical for n <= 100. */
export const JACOBI_MAX_SWEEPS = 60;

/** A column pair counts as orthogonal when |cos| between them is below this (double precision). */
export const JACOBI_TOL = 1e-15;

/** Cap on Newton steps for the inverse; from the affine start it converges in 3-6 steps. */
export const NEWTON_MAX_ITER = 50;

/** Newton stops when the step is below this, relative to the control set's strip extent. */
export const NEWTON_REL_TOL = 1e-12;

/**
 * Newton also stops when the residual is within this many ulps of max(|X|, |Y|): the forward map
 * rounds its output to about one ulp, so at UTM-size coordinates (1e7) nothing closer exists.
 */
export const NEWTON_RESIDUAL_ULPS = 4;

/**
 * Cap on one Newton step from a search seed, in the controls' strip extents: it keeps the
 * iteration in the seed's basin instead of jumping across a fold (and halves the search's cost
 * on Table 1's eq. (7) corrections).
 */
export const NEWTON_MAX_STEP = 0.25;

/**
 * The inverse returns the preimage nearest the affine start, and none (NaN, flagged extrapolated)
 * farther than this many strip extents from it: there it lies on another sheet of a folded
 * polynomial, not where the point was meant. Table 1's leberl1972 sent points at S = 30-70,
 * t = -10 to S = 455-483, 7 extents away.
 */
export const NEWTON_MAX_DRIFT = 2;

/** A root within this many extents of the affine start is taken without searching for a nearer one. */
export const NEWTON_TRUST = 1;

/**
 * Spacing (extents) of the seed grid searched when Newton from the affine start fails or lands
 * far: 1257 points over the NEWTON_MAX_DRIFT disc. On Table 1, derenyi1974's near sheet at
 * S = 60-80, t = -10 is a valley ~5 units wide across a 60-unit extent: a grid of 0.5 missed it.
 */
export const NEWTON_SEED_SPACING = 0.1;

/** Newton runs from this many seeds of the grid, those with the smallest residual. */
export const NEWTON_SEEDS = 4;

/** Step halvings per Newton step when the residual grows (the polynomial folds nearby). */
export const NEWTON_MAX_HALVINGS = 30;
