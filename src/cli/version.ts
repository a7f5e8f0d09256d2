/** The version `unbend --version` prints: package.json's, so there is one place to bump it. */
import pkg from "../../package.json" with { type: "json" };

export const VERSION: string = pkg.version;
