/** Exact test cases and a flight simulator: correspondences that come from geometry, not from a model. */
export { parabola, type Parabola } from "./parabola";
export { seededRng, type Rng } from "./random";
export {
  simulateFlight,
  DEFAULT_STEP,
  type Flight,
  type FlightSpec,
  type ImagePoint,
  type Manoeuvre,
  type Vec,
  type Wander,
} from "./flight";
export {
  makeControls,
  makeTargets,
  straight,
  circle,
  sCurve,
  turnInWind,
  turnInWindOffLine,
  uTurn,
  wandering7,
  realistic130km,
  scenarios,
  CASE_AIRSPEED,
  GRAVITY,
  turnRateForBank,
  type ImageTarget,
  type Noise,
  type RealisticOptions,
  type Scenario,
  type ScenarioMeta,
  type ScenarioOptions,
  type TruthPoint,
} from "./scenarios";
