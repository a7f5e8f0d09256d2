/**
 * The rectified strip drawn by WebGL 2: each triangle (its sides moved SEAM_PX out, its strip
 * pixels extrapolated with them) from the pyramid level its scale wants, batched by the level's chunk it
 * touches, one draw a chunk (the chunks are textures, uploaded once and kept up to
 * MAX_TEXTURE_TEXELS), within the drawn part's outline (a stencil, as Canvas 2D clips to it); a
 * fragment is hatched as extrapolated from its strip pixel's S. Several strips are drawn in turn,
 * each within its own outline (the outlines themselves are the footprints' SVG, footprints.ts).
 * Faster than Canvas 2D here, in software (SwiftShader) too (docs/overlay.md).
 */
import type { Pyramid } from "../image/messages";
import { builtLevel, chooseLevel, rectsTouching } from "../image/pyramid";
import { CRISP_ABOVE, SEAM_PX, onScreen, type Pt, type RectifiedDrawer, type RectifiedFrame } from "./frame";

/** Texels kept uploaded at most: eight full chunks (2048²), 128 MB of RGBA; the least recently drawn go first. */
const MAX_TEXTURE_TEXELS = 8 * 2048 * 2048;
/**
 * A corner moves SEAM_PX |a + b| / (1 + a.b) for its sides' normals a, b; 1 + a.b is kept above
 * this, so a corner sharper than 29 degrees moves at most 4 SEAM_PX (its sides a little less than
 * SEAM_PX near it) and a sliver's corner is not carried far along its own affine map.
 */
const MITER_FLOOR = 0.125;
/** A batch's key: level k's chunk i at a smoothing is (k MAX_CHUNKS + i) 2 + crisp (a level has fewer chunks: 16384² in 2048²). */
const MAX_CHUNKS = 65536;
/** Floats a vertex: CSS x, y, strip col, row. */
const FLOATS = 4;

const VERTEX = `#version 300 es
in vec2 a_xy;
in vec2 a_uv;
uniform vec2 u_size;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = vec4(a_xy.x / u_size.x * 2.0 - 1.0, 1.0 - a_xy.y / u_size.y * 2.0, 0.0, 1.0);
}`;

// Premultiplied colours throughout (the canvas's default): the hatching is source-over, as the
// Canvas 2D pattern (a 45% white wash, then 70% grey lines 8 CSS px apart, down to the left).
const FRAGMENT = `#version 300 es
precision highp float;
in vec2 v_uv;
uniform sampler2D u_tex;
uniform vec4 u_chunk;
uniform float u_factor;
uniform vec3 u_S;
uniform vec2 u_covered;
uniform vec2 u_size;
uniform float u_ratio;
uniform bool u_stencil;
out vec4 colour;
void main() {
  // The outline's fan, into the stencil only (no colour written).
  if (u_stencil) {
    colour = vec4(1.0);
    return;
  }
  vec2 p = v_uv / u_factor - u_chunk.xy;
  if (p.x < 0.0 || p.y < 0.0 || p.x >= u_chunk.z || p.y >= u_chunk.w) discard;
  float S = dot(u_S, vec3(v_uv, 1.0));
  vec4 c = texture(u_tex, p / u_chunk.zw);
  if (S < u_covered.x || S > u_covered.y) {
    c = 0.45 * vec4(1.0) + 0.55 * c;
    vec2 css = vec2(gl_FragCoord.x / u_ratio, u_size.y - gl_FragCoord.y / u_ratio);
    if (mod(css.x + css.y + 0.7, 8.0) < 1.4) c = 0.7 * vec4(vec3(60.0 / 255.0), 1.0) + 0.3 * c;
  }
  colour = c;
}`;

const UNIFORMS = ["u_size", "u_tex", "u_chunk", "u_factor", "u_S", "u_covered", "u_ratio", "u_stencil"] as const;

/** One draw: the triangles of one level's chunk, at one smoothing. */
interface Batch {
  readonly level: number;
  readonly chunk: number;
  readonly crisp: boolean;
  readonly data: number[];
}

function compiled(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const s = gl.createShader(type)!;
  gl.shaderSource(s, source);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`shader: ${gl.getShaderInfoLog(s) ?? ""}`);
  return s;
}

export class GlDrawer implements RectifiedDrawer {
  private readonly program: WebGLProgram;
  private readonly buffer: WebGLBuffer;
  private readonly at = {} as Record<(typeof UNIFORMS)[number], WebGLUniformLocation | null>;
  /** The chunks uploaded, with the frame each was last drawn in. */
  private readonly textures = new Map<ImageBitmap, { texture: WebGLTexture; texels: number; drawn: number }>();
  private texels = 0;
  private frames = 0;
  /** The pyramids drawn last: textures of chunks in none of them go when these change. */
  private pyramids: readonly Pyramid[] = [];

  constructor(private readonly gl: WebGL2RenderingContext) {
    const p = gl.createProgram();
    gl.attachShader(p, compiled(gl, gl.VERTEX_SHADER, VERTEX));
    gl.attachShader(p, compiled(gl, gl.FRAGMENT_SHADER, FRAGMENT));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(`program: ${gl.getProgramInfoLog(p) ?? ""}`);
    this.program = p;
    for (const n of UNIFORMS) this.at[n] = gl.getUniformLocation(p, n);
    this.buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    const xy = gl.getAttribLocation(p, "a_xy"),
      uv = gl.getAttribLocation(p, "a_uv");
    gl.enableVertexAttribArray(xy);
    gl.enableVertexAttribArray(uv);
    gl.vertexAttribPointer(xy, 2, gl.FLOAT, false, 4 * FLOATS, 0);
    gl.vertexAttribPointer(uv, 2, gl.FLOAT, false, 4 * FLOATS, 8);
    // The bitmaps are straight alpha, the canvas premultiplied.
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, true);
  }

  draw(frames: readonly RectifiedFrame[]): void {
    const gl = this.gl;
    this.frames++;
    this.follow(frames.map((f) => f.pyramid));
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.clearColor(0, 0, 0, 0);
    gl.clearStencil(0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    if (!frames.length) return;
    gl.useProgram(this.program);
    const at = this.at;
    gl.uniform1i(at.u_tex, 0);
    gl.activeTexture(gl.TEXTURE0);
    for (const f of frames) {
      if (f.outline.length < 3) continue;
      gl.clear(gl.STENCIL_BUFFER_BIT);
      this.clipTo(f.outline);
      gl.uniform2f(at.u_size, gl.drawingBufferWidth / f.ratio, gl.drawingBufferHeight / f.ratio);
      gl.uniform3f(at.u_S, ...f.S);
      gl.uniform2f(at.u_covered, ...f.covered);
      gl.uniform1f(at.u_ratio, f.ratio);
      for (const b of batches(f).values()) {
        const level = f.pyramid.levels[b.level]!,
          ch = level.chunks[b.chunk]!;
        gl.bindTexture(gl.TEXTURE_2D, this.texture(ch.bitmap));
        const filter = b.crisp ? gl.NEAREST : gl.LINEAR;
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
        gl.uniform4f(at.u_chunk, ch.x, ch.y, ch.w, ch.h);
        gl.uniform1f(at.u_factor, level.factor);
        gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(b.data), gl.STREAM_DRAW);
        gl.drawArrays(gl.TRIANGLES, 0, b.data.length / FLOATS);
      }
    }
    this.evict();
    gl.disable(gl.STENCIL_TEST);
  }

  /** Other pyramids than last time: the textures of chunks in none of them go (a refined pyramid keeps its coarse chunks'). */
  private follow(pyramids: readonly Pyramid[]): void {
    if (pyramids.length === this.pyramids.length && pyramids.every((p, i) => p === this.pyramids[i])) return;
    this.pyramids = pyramids;
    const live = new Set(pyramids.flatMap((p) => p.levels.flatMap((l) => l.chunks.map((c) => c.bitmap))));
    for (const [bitmap, t] of this.textures) {
      if (live.has(bitmap)) continue;
      this.gl.deleteTexture(t.texture);
      this.textures.delete(bitmap);
      this.texels -= t.texels;
    }
  }

  /**
   * Only the drawn part's outline is drawn in from here on (as Canvas 2D clips to it): the polygon
   * into the stencil as a fan whose triangles invert it (even-odd, so any simple polygon), then
   * the stencil tested. The image's edge is the outline's, under its footprint's line.
   */
  private clipTo(outline: readonly Pt[]): void {
    const gl = this.gl,
      fan = new Float32Array(outline.length * FLOATS);
    outline.forEach(([x, y], i) => fan.set([x, y, 0, 0], i * FLOATS));
    gl.enable(gl.STENCIL_TEST);
    gl.colorMask(false, false, false, false);
    gl.stencilMask(1);
    gl.stencilFunc(gl.ALWAYS, 0, 1);
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.INVERT);
    gl.uniform1i(this.at.u_stencil, 1);
    gl.bufferData(gl.ARRAY_BUFFER, fan, gl.STREAM_DRAW);
    gl.drawArrays(gl.TRIANGLE_FAN, 0, outline.length);
    gl.colorMask(true, true, true, true);
    gl.stencilFunc(gl.EQUAL, 1, 1);
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP);
    gl.uniform1i(this.at.u_stencil, 0);
  }

  /** Textures, buffer and program deleted, and the context let go (a browser keeps a few at most). */
  dispose(): void {
    this.dropTextures();
    this.gl.deleteBuffer(this.buffer);
    this.gl.deleteProgram(this.program);
    this.gl.getExtension("WEBGL_lose_context")?.loseContext();
  }

  /** The chunk's texture, uploaded on first use. */
  private texture(bitmap: ImageBitmap): WebGLTexture {
    const kept = this.textures.get(bitmap);
    if (kept) {
      kept.drawn = this.frames;
      return kept.texture;
    }
    const gl = this.gl,
      texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
    const texels = bitmap.width * bitmap.height;
    this.textures.set(bitmap, { texture, texels, drawn: this.frames });
    this.texels += texels;
    return texture;
  }

  /** Past MAX_TEXTURE_TEXELS, the least recently drawn textures go (never those of this frame). */
  private evict(): void {
    if (this.texels <= MAX_TEXTURE_TEXELS) return;
    const old = [...this.textures].filter(([, t]) => t.drawn < this.frames).sort((a, b) => a[1].drawn - b[1].drawn);
    for (const [bitmap, t] of old) {
      if (this.texels <= MAX_TEXTURE_TEXELS) break;
      this.gl.deleteTexture(t.texture);
      this.textures.delete(bitmap);
      this.texels -= t.texels;
    }
  }

  private dropTextures(): void {
    for (const t of this.textures.values()) this.gl.deleteTexture(t.texture);
    this.textures.clear();
    this.texels = 0;
  }
}

/** Each triangle, grown by SEAM_PX (its strip pixels with it), in the batch of each chunk it touches at its level. */
function batches(f: RectifiedFrame): Map<number, Batch> {
  const out = new Map<number, Batch>();
  const levels = f.pyramid.levels,
    built = levels.map((l) => l.chunks.length > 0);
  for (const tr of f.triangles) {
    const m = onScreen(tr, f.scale, f.origin);
    if (!m) continue;
    const screenPerPixel = f.ratio * Math.sqrt(Math.abs(m.A * m.D - m.B * m.C));
    const k = builtLevel(chooseLevel(screenPerPixel, levels.length), built);
    if (k === undefined) continue;
    const level = levels[k]!,
      g = level.factor;
    const crisp = screenPerPixel * g >= CRISP_ABOVE;
    const vertices = grownVertices(m);
    const [u0, u1, u2] = tr.u,
      [v0, v1, v2] = tr.v;
    const umin = Math.min(u0, u1, u2) / g,
      umax = Math.max(u0, u1, u2) / g,
      vmin = Math.min(v0, v1, v2) / g,
      vmax = Math.max(v0, v1, v2) / g;
    for (const i of rectsTouching(level.chunks, umin - 1, umax + 1, vmin - 1, vmax + 1)) {
      const key = (k * MAX_CHUNKS + i) * 2 + (crisp ? 1 : 0);
      let b = out.get(key);
      if (!b) out.set(key, (b = { level: k, chunk: i, crisp, data: [] }));
      for (const v of vertices) b.data.push(v);
    }
  }
  return out;
}

/**
 * The triangle with each side moved SEAM_PX outward (its corners where the moved sides meet), and
 * the strip pixels there by the triangle's own affine map: x, y, u, v thrice. Pushing the corners
 * out along the lines to the centroid moved a side less than that (at its middle, a third of it
 * on a quad's half), and cracks where a coarse quad meets two fine ones showed (e2e/rectified.spec.ts).
 */
function grownVertices(m: NonNullable<ReturnType<typeof onScreen>>): number[] {
  const { xs, ys, A, B, C, D, E, F } = m;
  // The sides' outward normals: the triangle's winding decides which side is out.
  const turn = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]) > 0 ? 1 : -1;
  const normal = (i: number): [number, number] => {
    const j = (i + 1) % 3,
      dx = xs[j]! - xs[i]!,
      dy = ys[j]! - ys[i]!,
      d = Math.hypot(dx, dy) || 1;
    return [(turn * dy) / d, (-turn * dx) / d];
  };
  const n = [normal(0), normal(1), normal(2)];
  const det = A * D - B * C;
  const out: number[] = [];
  for (let k = 0; k < 3; k++) {
    // Corner k joins side k - 1 (into it) and side k (out of it); the miter is their normals' sum over 1 + their cosine.
    const [ax, ay] = n[(k + 2) % 3]!,
      [bx, by] = n[k]!;
    const c = Math.max(1 + ax * bx + ay * by, MITER_FLOOR);
    const x = xs[k]! + (SEAM_PX * (ax + bx)) / c,
      y = ys[k]! + (SEAM_PX * (ay + by)) / c;
    // (u, v) from (x, y): the inverse of x = A u + C v + E, y = B u + D v + F.
    out.push(x, y, (D * (x - E) - C * (y - F)) / det, (A * (y - F) - B * (x - E)) / det);
  }
  return out;
}
