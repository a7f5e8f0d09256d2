/** What the main thread and the decoding worker say to each other. */

/** Open this file (its bytes as a Blob) under `name`, for messages. */
export interface DecodeRequest {
  readonly id: number;
  readonly name: string;
  readonly blob: Blob;
}

/** One chunk of a pyramid level: where it sits in the level, and its pixels. */
export interface Chunk {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
  readonly bitmap: ImageBitmap;
}

/** Level k: the image downsampled `factor` = 2^k times. */
export interface Level {
  readonly factor: number;
  readonly width: number;
  readonly height: number;
  readonly chunks: readonly Chunk[];
}

export interface Pyramid {
  readonly width: number;
  readonly height: number;
  /** Every level, finest first; a level not built yet has no chunks. */
  readonly levels: readonly Level[];
  /** All levels are built (the full resolution is there). */
  readonly complete: boolean;
  /** How the pixels were brought to 8 bits, when they were (16-bit TIFF). */
  readonly note?: string;
  /**
   * The file itself, when its samples have 16 bits (a 16-bit PNG, an unsigned 16-bit grey or RGB
   * TIFF) that the levels' 8 do not keep: the GeoTIFF export reads them from it.
   */
  readonly source16?: Blob;
}

export type DecodeReply =
  | { readonly id: number; readonly type: "progress"; readonly fraction: number; readonly stage: string }
  /** Some levels are built: the coarse ones first (a first view), then the rest with `pyramid.complete`. */
  | { readonly id: number; readonly type: "levels"; readonly pyramid: Pyramid }
  | { readonly id: number; readonly type: "error"; readonly message: string };

/** An image refused for a reason that the message already says in full (naming the file). */
export class ImageRefused extends Error {
  override readonly name = "ImageRefused";
}
