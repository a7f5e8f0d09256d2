/** What the page and the GeoTIFF export worker say to each other. */
import type { OutputGrid } from "../../raster";
import type { Project } from "../../state";

export interface GeoTiffRequest {
  readonly project: Project;
  /** The output pixel in map units. */
  readonly pixel: number;
  readonly nearest: boolean;
  /** The strip's size and its full-resolution level's chunks (cloned, not transferred: the page keeps drawing them). */
  readonly width: number;
  readonly height: number;
  readonly chunks: readonly { x: number; y: number; w: number; h: number; bitmap: ImageBitmap }[];
  /** The strip's file, when its 16-bit samples are to be kept (the chunks have 8), and its name for messages. */
  readonly source16?: { readonly blob: Blob; readonly name: string };
}

export type GeoTiffReply =
  | { readonly type: "progress"; readonly fraction: number; readonly stage: string }
  | {
      readonly type: "done";
      readonly blob: Blob;
      readonly grid: OutputGrid;
      readonly level: number;
      readonly bands: 1 | 3;
      readonly depth: 8 | 16;
      /** The world file's text, on a planar map. */
      readonly world?: string;
    }
  | { readonly type: "error"; readonly message: string };
