/** A drift leg in words and table cells: the arrow's name and hover text, the tracks table's row. No DOM. */
import type { Leg, LegError } from "../../tracks";
import { fixed } from "../panels/format";

/**
 * A leg's key among all tracks' legs, "<floe>#<leg>": unique, as a floe's legs are numbered from 1
 * and the number, all digits, follows the last "#".
 */
export const legKey = (leg: Pick<Leg, "floe" | "index">): string => `${leg.floe}#${leg.index}`;

/** "north" as the direction is measured: from grid north on a planar map, true north on a geographic one. */
export const northOf = (geographic: boolean): string => (geographic ? "true north" : "grid north");

const km = (x: number | undefined) => fixed(x, 3);
const speed = (x: number | undefined) => fixed(x, 2);
const degrees = (x: number | undefined) => fixed(x, 1);

/** The arrow's accessible name: floe, leg, speed and direction, short enough to hear in passing. */
export function legName(leg: Leg): string {
  const how =
    leg.speedKmPerDay === undefined
      ? "no speed (the strips are at the same instant)"
      : `${speed(leg.speedKmPerDay)} km/day${leg.direction === undefined ? "" : ` toward ${degrees(leg.direction)}°`}`;
  return `drift of floe ${leg.floe}, leg ${leg.index}: ${how}`;
}

/**
 * What hovering (or focusing) the arrow says, a line each: the floe and its strips, the speed in
 * km/day and cm/s, the direction and from which north, dt and distance, the 1-sigma, why a number
 * is missing, and the error against the truth where it is known.
 */
export function legLines(leg: Leg, geographic: boolean, error?: LegError): string[] {
  const lines = [
    `floe ${leg.floe}, leg ${leg.index}: strip ${leg.from.strip} → strip ${leg.to.strip}`,
    leg.speedKmPerDay === undefined
      ? "no speed: both sightings are at the same instant"
      : `${speed(leg.speedKmPerDay)} km/day (${speed(leg.speedCmPerS)} cm/s)`,
    leg.direction === undefined
      ? "no direction: no motion"
      : `toward ${degrees(leg.direction)}° from ${northOf(geographic)}`,
    `dt ${fixed(leg.dtHours, 2)} h, ${km(leg.distanceKm)} km`,
  ];
  if (leg.sigmaKm !== undefined) lines.push(`±${km(leg.sigmaKm)} km (1σ), ±${speed(leg.speedSigmaKmPerDay)} km/day`);
  if (error) lines.push(`error vs truth ${km(error.displacementKm)} km`);
  if (leg.problem) lines.push(leg.problem);
  return lines;
}

/** The tracks table's columns; the two error columns only when some leg has a truth. */
export function legColumns(geographic: boolean, truth: boolean): string[] {
  return [
    "floe",
    "leg",
    "from strip",
    "from time",
    "to strip",
    "to time",
    "dt (h)",
    "dX (km)",
    "dY (km)",
    "distance (km)",
    "speed (km/day)",
    "speed (cm/s)",
    `direction (° from ${northOf(geographic)})`,
    "1σ (km)",
    ...(truth ? ["error vs truth (km)", "speed error (km/day)"] : []),
  ];
}

/** A leg's row, cell by cell as legColumns names them (an en dash where a number is not known). */
export function legCells(leg: Leg, truth: boolean, error?: LegError): string[] {
  return [
    leg.floe,
    String(leg.index),
    leg.from.strip,
    leg.from.time,
    leg.to.strip,
    leg.to.time,
    fixed(leg.dtHours, 2),
    km(leg.dXKm),
    km(leg.dYKm),
    km(leg.distanceKm),
    speed(leg.speedKmPerDay),
    speed(leg.speedCmPerS),
    degrees(leg.direction),
    km(leg.sigmaKm),
    ...(truth ? [km(error?.displacementKm), speed(error?.speedKmPerDay)] : []),
  ];
}
