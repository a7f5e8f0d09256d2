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
  readonly levels: readonly Level[];
  /** How the pixels were brought to 8 bits, when they were (16-bit TIFF). */
  readonly note?: string;
}

export type DecodeReply =
  | { readonly id: number; readonly type: "progress"; readonly fraction: number; readonly stage: string }
  | { readonly id: number; readonly type: "done"; readonly pyramid: Pyramid }
  | { readonly id: number; readonly type: "error"; readonly message: string };

/** An image refused for a reason that the message already says in full (naming the file). */
export class ImageRefused extends Error {
  override readonly name = "ImageRefused";
}
