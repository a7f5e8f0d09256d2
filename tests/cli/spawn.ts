import { spawnSync } from "node:child_process";
import { mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

/** The repository's root, where `npm run unbend` runs. */
export const root = new URL("../..", import.meta.url).pathname;

/**
 * Spawn the command line as `npm run unbend` runs it: `node bin/unbend.js` (package.json's script
 * and bin), without npm itself in front, which costs 0.35 s a spawn (cli.test.ts 31 -> 25 s).
 * npmUnbend goes through npm, for the README's own command.
 */
export function unbend(...args: string[]) {
  const r = spawnSync(process.execPath, [`${root}bin/unbend.js`, ...args], { cwd: root, encoding: "utf8" });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** Spawn the command line exactly as the README has users do: `npm run --silent unbend -- ...`. */
export function npmUnbend(...args: string[]) {
  const r = spawnSync("npm", ["run", "--silent", "unbend", "--", ...args], { cwd: root, encoding: "utf8" });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** Run a bash script (redirections, pipes) with `$UNBEND` the command line as npm runs it (node bin/unbend.js), from `cwd`. */
export function bash(script: string, options: { cwd?: string; env?: Record<string, string>; timeout?: number } = {}) {
  const r = spawnSync("bash", ["-c", script], {
    cwd: options.cwd ?? root,
    encoding: "utf8",
    env: { ...process.env, UNBEND: `${process.execPath} ${root}bin/unbend.js`, ...options.env },
    timeout: options.timeout ?? 110_000,
    maxBuffer: 256 * 1024 * 1024,
  });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr, signal: r.signal };
}

/** A writer of input files into a fresh temporary folder named after `prefix`. */
export function scratch(prefix: string): (name: string, text: string) => string {
  const dir = mkdtempSync(join(tmpdir(), prefix));
  return (name, text) => {
    const path = join(dir, name);
    writeFileSync(path, text);
    return path;
  };
}
