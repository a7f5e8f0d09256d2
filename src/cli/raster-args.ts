/**
 * The flags of rectify and geoloc: `--flag value` pairs and the lone `--nearest`; a problem is a
 * UsageError, reported as the contract's one line and the usage.
 */
import { crabProblem, MODELS } from "../geometry";
import { isDecimal } from "../io";

export class RasterUsageError extends Error {}

export interface RasterArgs {
  readonly command: "rectify" | "geoloc";
  readonly project: string;
  readonly strip: string;
  readonly out: string;
  readonly model?: string;
  readonly k?: number;
  /** `--crab`: the crab angle in degrees, fixed in the fit. */
  readonly crab?: number;
  /** rectify: output pixel in map units. */
  readonly pixel?: number;
  readonly nearest: boolean;
  /** geoloc: strip pixels between geolocation samples. */
  readonly step?: number;
  /** The project's strip the scan is (needed when the project has several). */
  readonly stripId?: string;
}

const VALUE_FLAGS = {
  rectify: ["--project", "--strip", "--out", "--pixel", "--model", "--k", "--crab", "--strip-id"],
  geoloc: ["--project", "--strip", "--out", "--step", "--model", "--k", "--crab", "--strip-id"],
} as const;
const SWITCHES = { rectify: ["--nearest"], geoloc: [] as string[] } as const;

function positive(flag: string, text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  const v = Number(text);
  if (text.trim() === "" || !Number.isFinite(v) || v <= 0)
    throw new RasterUsageError(`${flag} must be a positive number, got '${text}'`);
  return v;
}

function crabOf(text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  // A decimal as the CSV reader takes it, as transform's --crab: Number() would take 0x10 as 16 and " 2 " as 2.
  if (!isDecimal(text)) throw new RasterUsageError(`--crab must be a number of degrees, got '${text}'`);
  const v = Number(text);
  const why = crabProblem(v);
  if (why) throw new RasterUsageError(`--crab: ${why}`);
  return v;
}

export function parseRasterArgs(argv: readonly string[]): RasterArgs {
  const [command, ...rest] = argv;
  if (command !== "rectify" && command !== "geoloc") throw new RasterUsageError(`unknown command '${command}'`);
  const opts = new Map<string, string>();
  let nearest = false;
  for (let i = 0; i < rest.length; i++) {
    const flag = rest[i]!;
    if ((SWITCHES[command] as readonly string[]).includes(flag)) {
      if (nearest) throw new RasterUsageError(`${flag} given twice`);
      nearest = true;
      continue;
    }
    if (!(VALUE_FLAGS[command] as readonly string[]).includes(flag))
      throw new RasterUsageError(`unknown option '${flag}' for ${command}`);
    const value = rest[i + 1];
    if (value === undefined) throw new RasterUsageError(`${flag} needs a value`);
    if (opts.has(flag)) throw new RasterUsageError(`${flag} given twice`);
    opts.set(flag, value);
    i++;
  }
  for (const f of ["--project", "--strip", "--out"])
    if (!opts.has(f)) throw new RasterUsageError(`${command} needs ${f}`);
  const model = opts.get("--model");
  if (model !== undefined && !Object.hasOwn(MODELS, model)) throw new RasterUsageError(`unknown model '${model}'`);
  const k = positive("--k", opts.get("--k")),
    pixel = positive("--pixel", opts.get("--pixel")),
    step = positive("--step", opts.get("--step"));
  const crab = crabOf(opts.get("--crab"));
  if (step !== undefined && !Number.isInteger(step))
    throw new RasterUsageError(`--step must be a whole number of pixels, got '${opts.get("--step")}'`);
  return {
    command,
    project: opts.get("--project")!,
    strip: opts.get("--strip")!,
    out: opts.get("--out")!,
    nearest,
    ...(model !== undefined ? { model } : {}),
    ...(k !== undefined ? { k } : {}),
    ...(crab !== undefined ? { crab } : {}),
    ...(pixel !== undefined ? { pixel } : {}),
    ...(step !== undefined ? { step } : {}),
    ...(opts.has("--strip-id") ? { stripId: opts.get("--strip-id")! } : {}),
  };
}
