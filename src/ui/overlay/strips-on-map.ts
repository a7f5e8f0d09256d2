/**
 * Every strip of the project on the map pane, each in its colour and with its own switch: the
 * current strip is the map pane's to draw (through the fit loop's fit, live in a drag); the others
 * are drawn here through their own fits (StripFits, shared with the tracks), their images decoded
 * on first want. Not called in a drag's frames: the other strips do not change then.
 */
import type { Transform } from "../../geometry";
import {
  currentIndex,
  deriveFrames,
  givenOf,
  stripIdOf,
  stripNameOf,
  stripsOf,
  targetsST,
  withStrips,
  type ImageRef,
  type Project,
  type Strip,
} from "../../state";
import type { StripFits } from "../fit/strip-fits";
import type { Pyramid } from "../image/messages";
import { storeKey, type ImageStore } from "../image/store";
import type { CurrentLook, MapPane, OtherStrip, StripOutlined } from "../panes/map-pane";
import { hiddenAmong, stripColours, stripsDrawn } from "./strip-colours";
import { stripOutlined } from "./strip-input";
import { StripsLegend, type LegendItem } from "./strips-legend";

/** A geographic pane's strips are mapped again once its centre has moved this many degrees of longitude (wrapNear's reference). */
const LON_STEP = 90;

/** What the strips on the map read and tell. */
export interface StripsHost {
  project(): Project;
  /** The map pane as it is now (rebuilt on a new kind of map). */
  pane(): MapPane;
  /** A control is being dragged: an image decoded meanwhile is drawn at the drop. */
  dragging(): boolean;
  /** A strip was shown or hidden by its box: the current strip's drawing and the session follow. */
  switched(): void;
}

/** A strip's drawing kept while its fit, image, targets, setup and the pane's world are the same. */
interface Kept {
  readonly fit: Transform;
  readonly pyramid: Pyramid | undefined;
  readonly targets: Strip["targets"];
  readonly setup: Strip["strip"];
  readonly pane: MapPane;
  readonly lonStep: number;
  readonly outlined: StripOutlined | undefined;
}

export class StripsOnMap {
  readonly legend = new StripsLegend((id, shown) => this.toggle(id, shown));
  private hidden = new Set<string>();
  private readonly kept = new WeakMap<Strip, Kept>();
  /** The image store keys of the strips drawn (a change to one of them redraws). */
  private wanted = new Set<string>();
  private readonly unsubscribe: () => void;

  constructor(
    private readonly host: StripsHost,
    private readonly fits: StripFits,
    private readonly store: ImageStore,
  ) {
    this.unsubscribe = store.subscribe((key) => {
      if (this.wanted.has(key) && !host.dragging()) this.draw(host.project());
    });
  }

  /** Stop following the image store. */
  dispose(): void {
    this.unsubscribe();
  }

  /** The current strip's id, colour and switch, for the map pane's drawing of it. */
  currentLook(p: Project): CurrentLook {
    const ids = stripsOf(p).map(stripIdOf),
      id = ids[currentIndex(p)]!;
    return { id, colour: stripColours(ids)[currentIndex(p)]!, shown: !this.hidden.has(id), several: ids.length > 1 };
  }

  /** The strips hidden, in the project's order (the session's). */
  hiddenStrips(): string[] {
    return hiddenAmong(stripsOf(this.host.project()).map(stripIdOf), this.hidden);
  }

  /** Hide these strips and show the others (a session restored). */
  setHidden(ids: readonly string[]): void {
    this.hidden = new Set(ids);
    this.draw(this.host.project());
    this.host.switched();
  }

  private toggle(id: string, shown: boolean): void {
    if (shown) this.hidden.delete(id);
    else this.hidden.add(id);
    this.draw(this.host.project());
    this.host.switched();
  }

  /** Draw the other strips of `p` on the map pane, and the legend. */
  draw(p: Project): void {
    const strips = stripsOf(p),
      pane = this.host.pane();
    const drawn = stripsDrawn(strips.map(stripIdOf), currentIndex(p), this.hidden);
    const problems = new Map<string, string>();
    this.wanted = new Set();
    const others: OtherStrip[] = [];
    for (const d of drawn) {
      if (d.current) continue;
      const got = this.outlinedOf(p, strips, d.index, pane);
      if ("problem" in got) problems.set(d.id, got.problem);
      else if (got.outlined) others.push({ id: d.id, colour: d.colour, outlined: got.outlined });
    }
    pane.setOthers(others);
    this.legend.render(this.items(p, problems));
  }

  private items(p: Project, problems: ReadonlyMap<string, string>): LegendItem[] {
    const current = currentIndex(p),
      strips = stripsOf(p),
      colours = stripColours(strips.map(stripIdOf));
    return strips.map((s, i) => {
      const id = stripIdOf(s),
        problem = problems.get(id);
      return {
        ...{ id, name: stripNameOf(s), colour: colours[i]!, current: i === current, shown: !this.hidden.has(id) },
        ...(problem !== undefined ? { problem } : {}),
      };
    });
  }

  /** Strip `index` of `strips` through its own fit (kept while nothing it reads changed), or why it cannot be drawn. */
  private outlinedOf(
    p: Project,
    strips: readonly Strip[],
    index: number,
    pane: MapPane,
  ): { outlined: StripOutlined | undefined } | { problem: string } {
    const s = strips[index]!;
    let frames: ReturnType<typeof deriveFrames>, fit: Transform;
    try {
      frames = deriveFrames(withStrips(p, strips, index));
      fit = this.fits.fit(s.controls, frames.controls, s.model, givenOf(s));
    } catch (e) {
      return { problem: e instanceof Error ? e.message : String(e) };
    }
    const pyramid = this.pyramidOf(s.strip.image),
      world = pane.paneWorld(),
      lonStep = world.geographic ? Math.round(world.lonRef / LON_STEP) : 0;
    const was = this.kept.get(s);
    if (
      was?.fit === fit &&
      was.pyramid === pyramid &&
      was.targets === s.targets &&
      was.setup === s.strip &&
      was.pane === pane &&
      was.lonStep === lonStep
    )
      return { outlined: was.outlined };
    const { t } = targetsST(s.targets, frames.strip);
    const placed = { fit, strip: frames.strip, map: frames.map, controls: frames.controls, targetT: t };
    const outlined = stripOutlined(placed, world, pyramid);
    this.kept.set(s, { fit, pyramid, targets: s.targets, setup: s.strip, pane, lonStep, outlined });
    return { outlined };
  }

  /** The strip image's pyramid once decoded (its decoding started on the first want), else undefined. */
  private pyramidOf(ref: ImageRef | undefined): Pyramid | undefined {
    if (!ref) return undefined;
    const key = storeKey(ref);
    this.wanted.add(key);
    const entry = this.store.get(key);
    if (!entry) {
      if (ref.src) this.store.openUrl(key, ref.name, ref.src);
      else if (ref.key) this.store.openKept(ref.key, ref.name);
    }
    return entry?.status === "ready" ? entry.pyramid : undefined;
  }
}
