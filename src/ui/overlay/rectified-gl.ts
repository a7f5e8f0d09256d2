/**
 * The rectified strip's triangles drawn by WebGL 2, to measure against Canvas 2D (docs/overlay.md):
 * each triangle from the pyramid level its scale wants, batched by the level's chunk it touches
 * (one draw a chunk, the fragments outside the chunk discarded), the drawn part and the hatching
 * of the extrapolated parts decided per fragment from the strip pixel's S and t, the outline as a
 * line loop.
 */
import type { Pyramid } from "../image/messages";
import { builtLevel, chooseLevel, rectsTouching } from "../image/pyramid";
import type { Triangle } from "./mesh";

/** Past this many screen pixels per level pixel, pixels are drawn as squares (as the Canvas 2D drawing). */
const CRISP_ABOVE = 2;

const VERTEX = `#version 300 es
in vec2 a_xy;
in vec2 a_uv;
uniform vec2 u_size;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = vec4(a_xy.x / u_size.x * 2.0 - 1.0, 1.0 - a_xy.y / u_size.y * 2.0, 0.0, 1.0);
}`;

const FRAGMENT = `#version 300 es
precision highp float;
in vec2 v_uv;
uniform sampler2D u_tex;
uniform vec4 u_chunk;
uniform float u_g;
uniform vec3 u_S;
uniform vec3 u_t;
uniform vec4 u_keep;
uniform vec2 u_strip;
uniform vec2 u_covered;
uniform float u_r;
uniform int u_mode;
out vec4 colour;
void main() {
  if (u_mode == 1) { colour = vec4(0.122, 0.137, 0.157, 1.0); return; }
  vec2 p = v_uv / u_g - u_chunk.xy;
  if (p.x < 0.0 || p.y < 0.0 || p.x >= u_chunk.z || p.y >= u_chunk.w) discard;
  vec3 uv1 = vec3(v_uv, 1.0);
  float S = dot(u_S, uv1), t = dot(u_t, uv1);
  if (S < u_keep.x || S > u_keep.y || t < u_keep.z || t > u_keep.w) discard;
  if (v_uv.x < 0.0 || v_uv.y < 0.0 || v_uv.x > u_strip.x || v_uv.y > u_strip.y) discard;
  vec4 c = texture(u_tex, p / u_chunk.zw);
  if (S < u_covered.x || S > u_covered.y) {
    c.rgb = mix(c.rgb, vec3(1.0), 0.45);
    vec2 f = gl_FragCoord.xy / u_r;
    if (mod(f.x + f.y, 8.0) < 1.0) c.rgb = mix(c.rgb, vec3(60.0 / 255.0), 0.7);
  }
  colour = c;
}`;

/** What the fragments need to know of the strip: its drawn part and covered S span, in S and t. */
export interface GlCut {
  readonly S: readonly [number, number, number];
  readonly t: readonly [number, number, number];
  /** S from, S to, t from, t to: the drawn part. */
  readonly keep: readonly [number, number, number, number];
  readonly covered: readonly [number, number];
}

function shader(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const s = gl.createShader(type)!;
  gl.shaderSource(s, source);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? "shader");
  return s;
}

/** The WebGL drawing of one canvas. */
export class GlDrawer {
  private readonly program: WebGLProgram;
  private readonly buffer: WebGLBuffer;
  private readonly textures = new Map<ImageBitmap, WebGLTexture>();
  private pyramid: Pyramid | undefined;
  private readonly at: Record<string, WebGLUniformLocation | null> = {};

  constructor(private readonly gl: WebGL2RenderingContext) {
    const p = gl.createProgram();
    gl.attachShader(p, shader(gl, gl.VERTEX_SHADER, VERTEX));
    gl.attachShader(p, shader(gl, gl.FRAGMENT_SHADER, FRAGMENT));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(p) ?? "program");
    this.program = p;
    for (const n of [
      "u_size",
      "u_tex",
      "u_chunk",
      "u_g",
      "u_S",
      "u_t",
      "u_keep",
      "u_strip",
      "u_covered",
      "u_r",
      "u_mode",
    ])
      this.at[n] = gl.getUniformLocation(p, n);
    this.buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    const xy = gl.getAttribLocation(p, "a_xy"),
      uv = gl.getAttribLocation(p, "a_uv");
    gl.enableVertexAttribArray(xy);
    gl.enableVertexAttribArray(uv);
    gl.vertexAttribPointer(xy, 2, gl.FLOAT, false, 16, 0);
    gl.vertexAttribPointer(uv, 2, gl.FLOAT, false, 16, 8);
  }

  private texture(bitmap: ImageBitmap): WebGLTexture {
    let t = this.textures.get(bitmap);
    if (t) return t;
    const gl = this.gl;
    t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
    this.textures.set(bitmap, t);
    return t;
  }

  /** Clear, then draw the triangles (world pixels at zoom 0, shown at `scale` less `origin`) and the outline (CSS px). */
  draw(
    pyramid: Pyramid | undefined,
    triangles: readonly Triangle[],
    scale: number,
    origin: { x: number; y: number },
    r: number,
    cut: GlCut | undefined,
    outline: readonly (readonly [number, number])[],
  ): void {
    const gl = this.gl;
    if (pyramid !== this.pyramid) {
      for (const t of this.textures.values()) gl.deleteTexture(t);
      this.textures.clear();
      this.pyramid = pyramid;
    }
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    if (!pyramid || !cut) return;
    gl.useProgram(this.program);
    const w = gl.drawingBufferWidth / r,
      h = gl.drawingBufferHeight / r;
    gl.uniform2f(this.at.u_size!, w, h);
    gl.uniform3f(this.at.u_S!, ...cut.S);
    gl.uniform3f(this.at.u_t!, ...cut.t);
    gl.uniform4f(this.at.u_keep!, ...cut.keep);
    gl.uniform2f(this.at.u_strip!, pyramid.width, pyramid.height);
    gl.uniform2f(this.at.u_covered!, ...cut.covered);
    gl.uniform1f(this.at.u_r!, r);
    gl.uniform1i(this.at.u_mode!, 0);
    gl.uniform1i(this.at.u_tex!, 0);
    gl.activeTexture(gl.TEXTURE0);
    const batches = this.batches(pyramid, triangles, scale, origin, r);
    for (const b of batches.values()) {
      const level = pyramid.levels[b.level]!,
        ch = level.chunks[b.chunk]!;
      gl.bindTexture(gl.TEXTURE_2D, this.texture(ch.bitmap));
      const filter = b.crisp ? gl.NEAREST : gl.LINEAR;
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
      gl.uniform4f(this.at.u_chunk!, ch.x, ch.y, ch.w, ch.h);
      gl.uniform1f(this.at.u_g!, level.factor);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(b.data), gl.STREAM_DRAW);
      gl.drawArrays(gl.TRIANGLES, 0, b.data.length / 4);
    }
    if (outline.length >= 3) {
      gl.uniform1i(this.at.u_mode!, 1);
      const data = new Float32Array(outline.length * 4);
      outline.forEach(([x, y], i) => data.set([x, y, 0, 0], 4 * i));
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STREAM_DRAW);
      gl.drawArrays(gl.LINE_LOOP, 0, outline.length);
    }
  }

  /** Each triangle's vertices (screen x, y and strip u, v) in the batch of each chunk it touches at its level. */
  private batches(
    pyramid: Pyramid,
    triangles: readonly Triangle[],
    scale: number,
    origin: { x: number; y: number },
    r: number,
  ): Map<number, { level: number; chunk: number; crisp: boolean; data: number[] }> {
    const out = new Map<number, { level: number; chunk: number; crisp: boolean; data: number[] }>();
    const built = pyramid.levels.map((l) => l.chunks.length > 0);
    for (const tr of triangles) {
      const xs = tr.x.map((x) => x * scale - origin.x),
        ys = tr.y.map((y) => y * scale - origin.y);
      const [u0, u1, u2] = tr.u,
        [v0, v1, v2] = tr.v;
      const det = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0);
      if (!(Math.abs(det) > 0)) continue;
      const area = (xs[1]! - xs[0]!) * (ys[2]! - ys[0]!) - (xs[2]! - xs[0]!) * (ys[1]! - ys[0]!);
      const screenPerPixel = r * Math.sqrt(Math.abs(area / det));
      const k = builtLevel(chooseLevel(screenPerPixel, pyramid.levels.length), built);
      if (k === undefined) continue;
      const level = pyramid.levels[k]!,
        g = level.factor;
      const crisp = screenPerPixel * g >= CRISP_ABOVE;
      const umin = Math.min(u0, u1, u2) / g,
        umax = Math.max(u0, u1, u2) / g,
        vmin = Math.min(v0, v1, v2) / g,
        vmax = Math.max(v0, v1, v2) / g;
      for (const i of rectsTouching(level.chunks, umin - 1, umax + 1, vmin - 1, vmax + 1)) {
        const key = (k * 4096 + i) * 2 + (crisp ? 1 : 0);
        let b = out.get(key);
        if (!b) out.set(key, (b = { level: k, chunk: i, crisp, data: [] }));
        for (let j = 0; j < 3; j++) b.data.push(xs[j]!, ys[j]!, tr.u[j]!, tr.v[j]!);
      }
    }
    return out;
  }

  /** Wait for the drawing to be done (for measurements): one pixel read back. */
  finish(): void {
    const px = new Uint8Array(4);
    this.gl.readPixels(0, 0, 1, 1, this.gl.RGBA, this.gl.UNSIGNED_BYTE, px);
  }
}
