import {
  DEFAULT_MODEL,
  FitError,
  MODELS,
  crabProblem,
  fitModel,
  crabUnused,
  fixedContradicts,
  givenOptions,
  scaleMagnitudeProblem,
  type Transform,
  type Control,
} from "../geometry";
import { InputError, columnIndex, isDecimal, parseCsv, readControls } from "../io";
import { checkAddedColumns } from "./added-columns";
import { checkControlCount, largeFitNotes } from "./fit-limits";
import { memorySource, type ByteSource } from "./files";
import { MAX_CONTROLS_BYTES, MAX_PROJECT_BYTES } from "./limits";
import { OutBuffer, OutputError, memorySink, type Sink } from "./output";
import { runProject } from "./project-mode";
import { TRACKS_OPTIONS, runTracks, type TracksArgs } from "./tracks";
import { csvWriter, streamPoints, type PointsMode } from "./stream";
import { oneLine, quoteName } from "./text";
import { VERSION } from "./version";
import { AcrossTrack, commentRows, commentWarning, warningLines } from "./warnings";

/** What a run of the command line produced. Nothing reaches stdout unless the run succeeded. */
export interface CliResult {
  readonly code: number;
  readonly stdout: string;
  readonly stderr: string;
}

/** Reads a named file as text; throws with a message when it cannot. */
export type ReadText = (path: string) => string;

/** The files and the output a run works with: the real ones (main.ts) or in memory (run()). */
export interface CliIo {
  /** A small file read whole as text (controls, project), at most `maxBytes`; `what` names its kind in a refusal. */
  readText(path: string, maxBytes: number, what: string): string;
  /** The points file, read a chunk at a time. */
  openPoints(path: string): ByteSource;
  readonly out: Sink;
}

export const USAGE = `usage:
  unbend --help | -h     this text
  unbend --version       the version
  unbend transform --controls C.csv --points P.csv [--model M] [--k K] [--crab DEG]
  unbend inverse   --controls C.csv --points Q.csv [--model M] [--k K] [--crab DEG]
  unbend transform --project P.json --points T.csv [--strip-id ID] [--format csv|geojson] [--model M] [--k K] [--crab DEG]
  unbend inverse   --project P.json --points Q.csv [--strip-id ID] [--model M] [--k K] [--crab DEG]
  unbend rectify   --project P.json --strip SCAN --out OUT.tif [--strip-id ID] [--pixel SIZE] [--model M] [--k K] [--crab DEG] [--nearest]
  unbend geoloc    --project P.json --strip SCAN --out DIR [--strip-id ID] [--step N] [--model M] [--k K] [--crab DEG]
  unbend tracks    --project P.json [--format csv|geojson] [--model M]
C.csv: id,S,t,X,Y[,enabled]   P.csv: id,S,t   Q.csv: id,X,Y (geographic map: id,lon,lat or projected id,X,Y)
T.csv: id,col,row (image pixels); --project prints S,t,X,Y (and lon,lat) or col,row,S,t
SCAN: TIFF, PNG or JPEG, grey or RGB, 8 or 16 bits; SIZE in map units (default the strip's ground pixel)
--strip-id: the project's strip to use (needed when it has several); tracks: every strip's floes, each strip
fitted with its own model, k and crab (--model: one model for all), as drift legs
--k, --crab: fixed in the fit instead of estimated (over a project's own). DEG: the crab angle from the flight's
log, track minus heading in degrees, + when the track runs left of the heading (flightpath only)
models: ${Object.keys(MODELS).join(", ")} (default ${DEFAULT_MODEL})`;

/** A command line that cannot be run: said in one line, then the hint. */
class UsageError extends Error {}

/** The one line after a usage error (the usage itself is --help's, on stdout). */
export const HINT = "Try 'unbend --help' for the usage.";

/** Flags that answer at once, wherever a flag may stand, and make the rest of the line moot. */
const HELP_FLAGS = ["--help", "-h"];
const VERSION_FLAG = "--version";
const OPTIONS = ["--controls", "--project", "--points", "--model", "--k", "--crab", "--format", "--strip-id"];

interface Args {
  command: "transform" | "inverse";
  /** Exactly one of controls and project. */
  controls?: string;
  project?: string;
  points: string;
  /** Given on the command line; otherwise the default (controls) or the project's. */
  model?: string;
  k?: number;
  /** `--crab`: the crab angle in degrees (Project.crabDegrees' sense). */
  crab?: number;
  format: "csv" | "geojson";
  /** `--strip-id`: the project's strip to work on. */
  stripId?: string;
}

/** What was asked for: help, the version, a run of transform or inverse, or the tracks. */
type Request = { kind: "help" } | { kind: "version" } | ({ kind: "run" } & Args) | ({ kind: "tracks" } & TracksArgs);

/** `--help`, `-h` or `--version` as the command or in place of an option (not as an option's value). */
function informational(argv: readonly string[]): "help" | "version" | undefined {
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    if (HELP_FLAGS.includes(a)) return "help";
    if (a === VERSION_FLAG) return "version";
    // Past the command, flags and values alternate: skip the value.
    if (i > 0) i++;
  }
  return undefined;
}

function parseRequest(argv: readonly string[]): Request {
  const asked = informational(argv);
  if (asked !== undefined) return { kind: asked };
  if (argv[0] === "tracks") return { kind: "tracks", ...parseTracksArgs(argv.slice(1)) };
  return { kind: "run", ...parseArgs(argv) };
}

/** tracks --project P.json [--format csv|geojson] [--model M]. */
function parseTracksArgs(rest: readonly string[]): TracksArgs {
  const opts = options(rest, TRACKS_OPTIONS);
  const project = opts.get("--project");
  if (project === undefined) throw new UsageError("tracks: --project is required");
  const model = opts.get("--model");
  if (model !== undefined && !Object.hasOwn(MODELS, model))
    throw new UsageError(`--model: unknown model '${model}' (${Object.keys(MODELS).join(", ")})`);
  const format = opts.get("--format") ?? "csv";
  if (format !== "csv" && format !== "geojson")
    throw new UsageError(`--format: must be csv or geojson, got '${format}'`);
  return { project, format, ...(model !== undefined ? { model } : {}) };
}

/** The flags and their values, each once. */
function options(rest: readonly string[], allowed: readonly string[] = OPTIONS): Map<string, string> {
  const opts = new Map<string, string>();
  for (let i = 0; i < rest.length; i += 2) {
    const flag = rest[i]!;
    if (!allowed.includes(flag)) {
      const eq = flag.indexOf("=");
      const joined = eq > 0 && allowed.includes(flag.slice(0, eq));
      throw new UsageError(
        joined
          ? `${flag}: unknown option (write '${flag.slice(0, eq)} ${flag.slice(eq + 1)}', with a space)`
          : `${flag}: unknown option`,
      );
    }
    const value = rest[i + 1];
    if (value === undefined) throw new UsageError(`${flag}: needs a value`);
    if (opts.has(flag)) throw new UsageError(`${flag}: given twice`);
    opts.set(flag, value);
  }
  return opts;
}

function parseK(text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  // A decimal as the CSV reader takes it: Number() would take 0x10 as 16 and " 2 " as 2.
  const k = Number(text);
  if (!isDecimal(text) || !(k > 0)) throw new UsageError(`--k: must be a positive number, got '${text}'`);
  const why = scaleMagnitudeProblem(k, text);
  if (why) throw new UsageError(`--k: ${why}`);
  return k;
}

function parseCrab(text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  if (!isDecimal(text)) throw new UsageError(`--crab: must be a number of degrees, got '${text}'`);
  const crab = Number(text);
  const why = crabProblem(crab);
  if (why) throw new UsageError(`--crab: ${why}`);
  return crab;
}

function parseArgs(argv: readonly string[]): Args {
  const [command, ...rest] = argv;
  if (command !== "transform" && command !== "inverse") {
    throw new UsageError(
      command === undefined
        ? "no command given: transform, inverse, tracks, rectify or geoloc"
        : `unknown command '${command}': transform, inverse, tracks, rectify or geoloc`,
    );
  }
  const opts = options(rest);
  const controls = opts.get("--controls"),
    project = opts.get("--project"),
    points = opts.get("--points");
  if (controls !== undefined && project !== undefined) throw new UsageError("give --controls or --project, not both");
  if (controls === undefined && project === undefined) throw new UsageError("--controls (or --project) is required");
  if (points === undefined) throw new UsageError("--points is required");
  const stripId = opts.get("--strip-id");
  if (stripId !== undefined && project === undefined)
    throw new UsageError("--strip-id: names a strip of a project: give --project (a controls file is one strip)");
  const model = opts.get("--model");
  if (model !== undefined && !Object.hasOwn(MODELS, model))
    throw new UsageError(`--model: unknown model '${model}' (${Object.keys(MODELS).join(", ")})`);
  const format = opts.get("--format") ?? "csv";
  if (format !== "csv" && format !== "geojson")
    throw new UsageError(`--format: must be csv or geojson, got '${format}'`);
  if (format === "geojson" && command !== "transform")
    throw new UsageError("--format geojson: inverse writes CSV only (GeoJSON is transform --project's)");
  if (format === "geojson" && project === undefined)
    throw new UsageError(
      "--format geojson: needs --project with a geographic map (S, t and X, Y alone have no longitude and latitude)",
    );
  const k = parseK(opts.get("--k")),
    crab = parseCrab(opts.get("--crab"));
  return {
    command,
    points,
    format,
    ...(controls !== undefined ? { controls } : {}),
    ...(project !== undefined ? { project } : {}),
    ...(model !== undefined ? { model } : {}),
    ...(k !== undefined ? { k } : {}),
    ...(crab !== undefined ? { crab } : {}),
    ...(stripId !== undefined ? { stripId } : {}),
  };
}

const part = (a: Float64Array, n: number) => a.subarray(0, n);

/** transform (id, S, t -> X, Y) or inverse (id, X, Y -> S, t) through a fit. */
function pairsMode(fit: Transform, model: string, forward: boolean, controls: readonly Control[]): PointsMode {
  const [a, b] = forward ? ["S", "t"] : ["X", "Y"];
  const added = forward ? ["X", "Y"] : ["S", "t"];
  return {
    model,
    across: new AcrossTrack(controls),
    columns: (header, line, file) => {
      const table = { file, header, headerLine: line, rows: [], commentLines: [] };
      const [id, ca, cb] = columnIndex(table, ["id", a, b]);
      checkAddedColumns(table, added);
      return { read: { id: id!, a: ca!, b: cb! }, added };
    },
    // transform reads t; inverse computes it, its second column.
    t: forward ? (rows, _out, i) => rows.b[i]! : (_rows, out, i) => out[1]![i]!,
    compute: (rows, [p, q], far) => {
      const n = rows.n,
        f = far.subarray(0, n);
      if (forward) fit.toMapInto(part(rows.a, n), part(rows.b, n), part(p!, n), part(q!, n), f);
      else fit.toImageInto(part(rows.a, n), part(rows.b, n), part(p!, n), part(q!, n), f);
    },
  };
}

/** `--controls C.csv`: fit the controls, then stream the points through; returns stderr's warnings. */
function runControls(args: Args & { controls: string }, io: CliIo, out: OutBuffer): string {
  const model = args.model ?? DEFAULT_MODEL;
  const ctable = parseCsv(io.readText(args.controls, MAX_CONTROLS_BYTES, "controls files"), args.controls);
  const { controls, lines } = readControls(ctable);
  checkControlCount(model, controls, args.controls, (i) => lines[i]!);
  const options = givenOptions({ k: args.k, crabDegrees: args.crab });
  let fit: Transform;
  try {
    fit = fitModel(model, controls, options);
  } catch (e) {
    if (e instanceof FitError) {
      throw new InputError(args.controls, e.index === undefined ? ctable.headerLine : lines[e.index]!, e.message);
    }
    throw e;
  }
  const points = io.openPoints(args.points);
  try {
    const mode = pairsMode(fit, model, args.command === "transform", controls);
    const report = streamPoints(points, mode, csvWriter(out));
    const contradicts = fixedContradicts(model, controls, options, fit);
    const more = [
      commentRows(ctable),
      commentWarning(args.points, report.comments),
      contradicts?.text,
      crabUnused(model, options),
      report.across.warning(model, report.total),
    ];
    return warningLines(fit, report, more, largeFitNotes(model, controls));
  } finally {
    points.close();
  }
}

/** `--project P.json`. */
function runProjectFile(args: Args & { project: string }, io: CliIo, out: OutBuffer): string {
  const projectText = io.readText(args.project, MAX_PROJECT_BYTES, "project files");
  const points = io.openPoints(args.points);
  try {
    return runProject(
      {
        command: args.command,
        projectPath: args.project,
        projectText,
        points,
        format: args.format,
        ...(args.model !== undefined ? { model: args.model } : {}),
        ...(args.k !== undefined ? { k: args.k } : {}),
        ...(args.crab !== undefined ? { crab: args.crab } : {}),
        ...(args.stripId !== undefined ? { stripId: args.stripId } : {}),
      },
      out,
    );
  } finally {
    points.close();
  }
}

/** The one line of an InputError: the file (quoted when its name holds a control character), the line, what. */
export const inputErrorLine = (e: InputError): string => `unbend: ${quoteName(e.file)}:${e.line}: ${oneLine(e.what)}\n`;

/**
 * Run the command line on argv (without the program name) with `io`'s files and output. Bad
 * input: one line on stderr, exit 2, nothing on stdout. A reader that goes away (EPIPE) ends the
 * run quietly, exit 0; any other failure to write is one line, exit 2.
 */
export function runWith(argv: readonly string[], io: CliIo): { code: number; stderr: string } {
  const out = new OutBuffer(io.out);
  try {
    const args = parseRequest(argv);
    if (args.kind === "help" || args.kind === "version") {
      out.text(`${args.kind === "help" ? USAGE : VERSION}\n`);
      out.flush();
      return { code: 0, stderr: "" };
    }
    const stderr =
      args.kind === "tracks"
        ? runTracks(args, io.readText(args.project, MAX_PROJECT_BYTES, "project files"), out)
        : args.project !== undefined
          ? runProjectFile({ ...args, project: args.project }, io, out)
          : runControls({ ...args, controls: args.controls! }, io, out);
    return { code: 0, stderr };
  } catch (e) {
    if (e instanceof OutputError) {
      if (e.code === "EPIPE") return { code: 0, stderr: "" };
      io.out.undo();
      return { code: 2, stderr: `unbend: ${e.message}\n` };
    }
    io.out.undo();
    if (e instanceof UsageError) return { code: 2, stderr: `unbend: ${oneLine(e.message)}\n${HINT}\n` };
    if (e instanceof InputError) return { code: 2, stderr: inputErrorLine(e) };
    return { code: 2, stderr: `unbend: internal error: ${oneLine(e instanceof Error ? e.message : String(e))}\n` };
  }
}

/** `read`'s failure as an InputError on line 1. */
function readOrRefuse(path: string, read: ReadText): string {
  try {
    return read(path);
  } catch (e) {
    const code = (e as { code?: string }).code;
    throw new InputError(path, 1, code === "ENOENT" ? "no such file" : `cannot read: ${code ?? String(e)}`);
  }
}

/** Run the command line on argv (without the program name), its files as text from `read`, stdout gathered. */
export function run(argv: readonly string[], read: ReadText): CliResult {
  const sink = memorySink();
  const io: CliIo = {
    readText: (path) => readOrRefuse(path, read),
    openPoints: (path) => memorySource(path, new TextEncoder().encode(readOrRefuse(path, read))),
    out: sink,
  };
  const { code, stderr } = runWith(argv, io);
  return { code, stdout: code === 0 ? sink.text() : "", stderr };
}
