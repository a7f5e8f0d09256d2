import { DEFAULT_MODEL, FitError, MODELS, fitModel, type Transform } from "../geometry";
import { InputError, formatCsv, parseCsv, readControls, readPairs } from "../io";

/** What a run of the command line produced. Nothing reaches stdout unless the run succeeded. */
export interface CliResult {
  readonly code: number;
  readonly stdout: string;
  readonly stderr: string;
}

/** Reads a named file as text; throws with a message when it cannot. */
export type ReadText = (path: string) => string;

export const USAGE = `usage:
  unbend transform --controls C.csv --points P.csv [--model M] [--k K]
  unbend inverse   --controls C.csv --points Q.csv [--model M] [--k K]
C.csv: id,S,t,X,Y[,enabled]   P.csv: id,S,t   Q.csv: id,X,Y
models: ${Object.keys(MODELS).join(", ")} (default ${DEFAULT_MODEL})`;

class UsageError extends Error {}

interface Args {
  command: "transform" | "inverse";
  controls: string;
  points: string;
  model: string;
  k?: number;
}

function parseArgs(argv: readonly string[]): Args {
  const [command, ...rest] = argv;
  if (command !== "transform" && command !== "inverse") {
    throw new UsageError(command === undefined ? "no command given" : `unknown command '${command}'`);
  }
  const opts = new Map<string, string>();
  for (let i = 0; i < rest.length; i++) {
    const flag = rest[i]!;
    const known = ["--controls", "--points", "--model", "--k"];
    if (!known.includes(flag)) throw new UsageError(`unknown option '${flag}'`);
    const value = rest[i + 1];
    if (value === undefined) throw new UsageError(`${flag} needs a value`);
    if (opts.has(flag)) throw new UsageError(`${flag} given twice`);
    opts.set(flag, value);
    i++;
  }
  const controls = opts.get("--controls"), points = opts.get("--points");
  if (controls === undefined) throw new UsageError("--controls is required");
  if (points === undefined) throw new UsageError("--points is required");
  const model = opts.get("--model") ?? DEFAULT_MODEL;
  if (!Object.hasOwn(MODELS, model)) throw new UsageError(`unknown model '${model}'`);
  const kText = opts.get("--k");
  let k: number | undefined;
  if (kText !== undefined) {
    k = Number(kText);
    if (kText.trim() === "" || !Number.isFinite(k) || k <= 0) throw new UsageError(`--k must be a positive number, got '${kText}'`);
  }
  return { command, controls, points, model, k };
}

function readTable(path: string, read: ReadText) {
  let text: string;
  try {
    text = read(path);
  } catch (e) {
    const code = (e as { code?: string }).code;
    throw new InputError(path, 1, code === "ENOENT" ? "no such file" : `cannot read: ${code ?? String(e)}`);
  }
  return parseCsv(text, path);
}

/** Run the command line on argv (without the program name). Pure apart from `read`. */
export function run(argv: readonly string[], read: ReadText): CliResult {
  try {
    const args = parseArgs(argv);
    const ctable = readTable(args.controls, read);
    const { controls, lines } = readControls(ctable);
    let fit: Transform;
    try {
      fit = fitModel(args.model, controls, args.k === undefined ? {} : { k: args.k });
    } catch (e) {
      if (e instanceof FitError) {
        throw new InputError(args.controls, e.index === undefined ? ctable.headerLine : lines[e.index]!, e.message);
      }
      throw e;
    }
    const ptable = readTable(args.points, read);
    const forward = args.command === "transform";
    const pairs = forward ? readPairs(ptable, "S", "t") : readPairs(ptable, "X", "Y");
    const n = pairs.ids.length;
    const outA = new Float64Array(n), outB = new Float64Array(n);
    if (forward) fit.toMapInto(pairs.a, pairs.b, outA, outB);
    else fit.toImageInto(pairs.a, pairs.b, outA, outB);
    for (let i = 0; i < n; i++) {
      if (!Number.isFinite(outA[i]!) || !Number.isFinite(outB[i]!)) {
        throw new InputError(args.points, ptable.rows[i]!.line, `point ${pairs.ids[i]}: ${args.model} gives no finite answer here`);
      }
    }
    const header = [...ptable.header, ...(forward ? ["X", "Y"] : ["S", "t"])];
    const rows = ptable.rows.map((r, i) => [...r.fields, String(outA[i]), String(outB[i])]);
    return { code: 0, stdout: formatCsv(header, rows), stderr: "" };
  } catch (e) {
    if (e instanceof UsageError) return { code: 2, stdout: "", stderr: `unbend: ${e.message}\n${USAGE}\n` };
    if (e instanceof InputError) return { code: 2, stdout: "", stderr: `unbend: ${e.message}\n` };
    return { code: 2, stdout: "", stderr: `unbend: internal error: ${e instanceof Error ? e.message : String(e)}\n` };
  }
}
