/** How much the UI draws in full; above these it draws less, so that a drag stays within a frame. */

/** Targets are labelled with their id up to this many; beyond it labels would cost more than they tell. */
export const LABEL_LIMIT = 50;

/** Above this many points, dots are squares (fillRect) and beam segments are left out: arcs cost ~10x more. */
export const FAST_POINTS = 500;

/** Rows shown in the targets table; the rest are on the map (a DOM row per target would not keep up with a drag). */
export const TARGET_ROWS = 100;
