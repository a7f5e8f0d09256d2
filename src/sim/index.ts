/** Exact test cases and a flight simulator: correspondences that come from geometry, not from a model. */
export { parabola, type Parabola } from "./parabola";
