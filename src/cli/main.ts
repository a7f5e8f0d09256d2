#!/usr/bin/env node
/** The unbend command line: `unbend transform|inverse --controls C.csv | --project P.json --points P.csv`, `unbend --help`, `unbend --version`. */
import { readFileSync } from "node:fs";
import { loadProjections } from "../crs";
import { run } from "./run";

await loadProjections();
const result = run(process.argv.slice(2), (path) => readFileSync(path, "utf8"));
if (result.stdout) process.stdout.write(result.stdout);
if (result.stderr) process.stderr.write(result.stderr);
process.exitCode = result.code;
