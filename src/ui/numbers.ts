/** Numbers in the page's sentences and captions. */
import { sig } from "../geometry";

/**
 * Below this a decimal is written in scientific notation: 0.00021 reads at a glance, 0.000021
 * already asks the reader to count zeros, and 0.0000000000021 cannot be read at all.
 */
const SCIENTIFIC_BELOW = 1e-4;

/**
 * x to `digits` significant figures (as sig), in scientific notation when it is small enough that
 * a decimal would start with a run of zeros: 0.0021 -> "0.0021", 2.1e-12 -> "2.1e-12", 1e-6 -> "1e-6".
 */
export function figures(x: number, digits = 2): string {
  if (!Number.isFinite(x) || x === 0 || Math.abs(x) >= SCIENTIFIC_BELOW) return sig(x, digits);
  const [mantissa = "", exponent = ""] = x.toExponential(digits - 1).split("e");
  const m = mantissa.includes(".") ? mantissa.replace(/0+$/, "").replace(/\.$/, "") : mantissa;
  // toExponential's rounding can carry to the threshold (9.99e-5 to two figures is 1.0e-4): sig writes it then.
  const e = Number(exponent);
  return e >= Math.log10(SCIENTIFIC_BELOW) ? sig(Number(`${m}e${e}`), digits) : `${m}e${e}`;
}
