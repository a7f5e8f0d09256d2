/** How the residual vectors are drawn on the map, and the caption that says so. */
import { figures } from "../numbers";
import { withUnit } from "../setup/units";

/** Residual vectors are drawn this fraction of the view's width long for the largest residual (rounded to a nice scale). */
const RESIDUAL_SHARE = 0.08;

/** The residuals' drawing: their scale (none, when they are not drawn) and the caption for it. */
export interface ResidualDrawing {
  readonly scale: number | undefined;
  readonly caption: string;
}

/**
 * How residual vectors whose largest is `largest` are drawn in a view `width` wide (both in planar
 * units, named `unit`): a power of ten times their length; or, zero to rounding (under `floor`),
 * not at all, as a trillion times a rounding error would draw noise as if it were the fit's.
 */
export function residualDrawing(largest: number, floor: number, width: number, unit: string): ResidualDrawing {
  const said = withUnit(figures(largest), unit);
  if (!(largest > floor))
    return { scale: undefined, caption: `residuals zero to rounding, not drawn (largest ${said})` };
  const scale = 10 ** Math.floor(Math.log10((RESIDUAL_SHARE * width) / largest));
  return { scale, caption: `residuals drawn ${residualScale(scale)} (largest ${said})` };
}

/** A residual drawing scale (a power of ten) in words: "100× their length", "at 1/1,000 of their length". */
export function residualScale(scale: number): string {
  if (scale >= 1) return `${EN.format(Math.round(scale))}× their length`;
  return `at 1/${EN.format(Math.round(1 / scale))} of their length`;
}

/** Numbers with English thousands separators, the format made once (toLocaleString makes one each call, in each drag frame). */
const EN = new Intl.NumberFormat("en");
