/** The session kept beside the project: both views, the tool, the selection, the layers, the rectified strip's opacity and the strips hidden. */
import type L from "leaflet";
import type { Project, Session, View } from "../state";
import { putView } from "./panes/framing";
import type { Panes } from "./panes/panes";
import type { Selection } from "./selection";
import type { Toolbar } from "./tools/toolbar";
import { TOOLS, type ToolName } from "./tools/tool-list";
import type { Tools } from "./tools/tools";

/** What the session is read from and restored into: the app's panes, tool, selection and layers. */
export interface SessionParts {
  readonly strip: L.Map;
  map(): L.Map;
  project(): Project;
  tool(): ToolName;
  useTool(tool: ToolName): void;
  selected(): ReadonlySet<string>;
  select(ids: ReadonlySet<string>): void;
  layers(): Record<string, boolean>;
  setLayer(name: string, on: boolean): void;
  /** The rectified strip's opacity, 0 to 1. */
  opacity(): number;
  setOpacity(opacity: number): void;
  /** The strips hidden on the map, by id. */
  hiddenStrips(): readonly string[];
  setHiddenStrips(ids: readonly string[]): void;
  /** Frame each pane whose view shows none of its content (a saved view may be far from it). */
  keepOnContent(): void;
}

const viewOf = (m: L.Map): View => {
  const c = m.getCenter();
  return { centre: [c.lat, c.lng], zoom: m.getZoom() };
};

/**
 * The session as the autosave keeps it: written whenever it changes (a pan or zoom, a tool, the
 * selection, a layer switched), never twice the same.
 */
export class SessionKeeper {
  private last = "";

  constructor(
    private readonly parts: SessionParts,
    private readonly save: (s: Session) => void,
  ) {}

  /** Follow a pane's view (the map pane's again each time it is rebuilt). */
  follow(map: L.Map): void {
    map.on("moveend", () => this.capture());
  }

  /** Save the session if it differs from the last one saved. */
  capture(): void {
    const p = this.parts;
    const s: { -readonly [K in keyof Session]: Session[K] } = {
      strip: viewOf(p.strip),
      map: { ...viewOf(p.map()), kind: p.project().map.kind },
      tool: p.tool(),
      selected: [...p.selected()],
      layers: p.layers(),
      opacity: p.opacity(),
    };
    const hidden = p.hiddenStrips();
    if (hidden.length) s.hiddenStrips = [...hidden];
    const text = JSON.stringify(s);
    if (text === this.last) return;
    this.last = text;
    this.save(s);
  }

  /**
   * Put a saved session back: the views (the map's only onto the same kind of map) where they
   * show the content (else the content framed), the layers, the selection of points the project
   * still has, the tool.
   */
  restore(s: Session): void {
    const p = this.parts,
      project = p.project();
    // Exactly as saved, even at the zoom the pane has already (where Leaflet would pan by whole pixels).
    if (s.strip) putView(p.strip, { centre: s.strip.centre as [number, number], zoom: s.strip.zoom });
    if (s.map && s.map.kind === project.map.kind)
      putView(p.map(), { centre: s.map.centre as [number, number], zoom: s.map.zoom });
    p.keepOnContent();
    for (const [name, on] of Object.entries(s.layers ?? {})) p.setLayer(name, on);
    if (s.opacity !== undefined) p.setOpacity(s.opacity);
    p.setHiddenStrips(s.hiddenStrips ?? []);
    const ids = new Set([...project.controls.map((c) => c.id), ...project.targets.map((t) => t.id)]);
    const selected = new Set((s.selected ?? []).filter((id) => ids.has(id)));
    if (selected.size) p.select(selected);
    if (s.tool && Object.hasOwn(TOOLS, s.tool)) p.useTool(s.tool as ToolName);
    this.capture();
  }
}

/** The app's parts the session is read from and restored into. */
export interface SessionSources {
  project(): Project;
  readonly panes: Panes;
  readonly tools: Tools;
  readonly toolbar: Toolbar;
  readonly selection: Selection;
  /** Draw the panes and tables again (a selection restored). */
  redraw(): void;
}

/** The session of the app's parts, saved through `save`, following both panes' views. */
export function keepSession(app: SessionSources, save: (s: Session) => void): SessionKeeper {
  const { panes, tools, toolbar, selection } = app;
  const session = new SessionKeeper(
    {
      strip: panes.strip.map,
      map: () => panes.mapPane.map,
      project: () => app.project(),
      tool: () => tools.tool,
      useTool: (t) => tools.use(t),
      selected: () => selection.ids,
      select: (ids) => {
        selection.set(ids);
        app.redraw();
      },
      layers: () => toolbar.layerStates(),
      setLayer: (name, on) => toolbar.setLayer(name, on),
      opacity: () => toolbar.opacityValue(),
      setOpacity: (o) => toolbar.setOpacity(o),
      hiddenStrips: () => panes.stripsOnMap.hiddenStrips(),
      setHiddenStrips: (ids) => panes.stripsOnMap.setHidden(ids),
      keepOnContent: () => {
        panes.strip.framing.frameIfOff();
        panes.mapPane.framing.frameIfOff();
      },
    },
    save,
  );
  session.follow(panes.strip.map);
  session.follow(panes.mapPane.map);
  return session;
}
