/** Named tolerances and caps for the comparison methods. Each says why it has its value. */

/**
 * Warn above this 2-norm condition number (inputs centred and isotropically scaled). Map picks
 * are good to about 1e-3 of the control set's extent; beyond 1e3 that noise can grow to the
 * size of the fitted coefficients. Measured: 12 controls spread in 2-D give 1.6 (affine) to
 * ~90 (cubic); Table 1's derenyi1974 and leberl1972 give 3.9e3 and 2.1e4.
 */
export const ILL_CONDITIONED = 1e3;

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

/** Step halvings per Newton step when the residual grows (the polynomial folds nearby). */
export const NEWTON_MAX_HALVINGS = 30;
