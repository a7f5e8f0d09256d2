/** Floe sightings across strips -> tracks and drift legs with uncertainty (DESIGN.md, Layout; docs/tracks.md), and their writers. */
export { buildTracks } from "./tracks";
export { parseInstant } from "../geometry";
export { writeTracksCsv, tracksCsvHeader } from "./csv";
export { writeTracksGeoJson, PLANAR_TRACKS_GEOJSON } from "./geojson";
export { TrackInputError, type Fix, type Leg, type Sighting, type Track, type TrackFrame, type Tracks } from "./types";
export {
  predictDrift,
  PREDICT_NEAR_KM,
  PREDICT_POWER,
  PREDICT_RADIUS_KM,
  type DriftPick,
  type DriftPrediction,
} from "./predict";
export { legErrors, type LegError, type TrueSighting } from "./truth";
