#!/usr/bin/env node
/** The unbend command line: `unbend transform|inverse --controls C.csv | --project P.json --points P.csv`, `unbend rectify|geoloc --project P.json --strip SCAN --out ...`, `unbend --help`, `unbend --version`. */
import { loadProjections } from "../crs";
import { loadInverse, loadModels } from "../geometry";
import { callerDirectory, openRegular, readText } from "./files";
import { MAX_POINTS_BYTES } from "./limits";
import { stdoutSink, stdoutWasClosed } from "./output";
import { RASTER_COMMANDS, runRaster } from "./raster-run";
import { runWith } from "./run";

await Promise.all([loadProjections(), loadModels(), loadInverse()]);
// Relative paths, read and written, are the caller's (npm runs its scripts in the package's root).
try {
  process.chdir(callerDirectory(process.env, process.cwd()));
} catch {
  // INIT_CWD gone: the working directory stays.
}
const argv = process.argv.slice(2);
if (RASTER_COMMANDS.includes(argv[0] ?? "")) {
  process.exitCode = await runRaster(
    argv,
    (s) => process.stdout.write(s),
    (s) => process.stderr.write(s),
  );
} else if (stdoutWasClosed()) {
  process.stderr.write(
    "unbend: stdout is closed, so the output would be lost: redirect it to a file (or to /dev/null)\n",
  );
  process.exitCode = 2;
} else {
  const base = process.cwd();
  const { code, stderr } = runWith(argv, {
    readText: (path, maxBytes, what) => readText(path, base, maxBytes, what),
    openPoints: (path) => openRegular(path, base, MAX_POINTS_BYTES, "points files"),
    out: stdoutSink(),
  });
  if (stderr) process.stderr.write(stderr);
  process.exitCode = code;
}
