/** The map pane's coordinates: planar X, Y and map coordinates as pane positions and back, through the frame last drawn. */
import L from "leaflet";
import { lonLatInto, wrapNear, type MapCoord, type MapFrame } from "../../crs";
import { metresPerPixel } from "./geo-view";
import { ll } from "./pane";
import type { PaneWorld } from "../overlay/strip-input";

/** Points drawn on a geographic map may be this share of a screen pixel off their exact lon/lat (see lonLatInto). */
const DRAW_TOLERANCE_PX = 0.25;

/**
 * Where things are on the map pane. On a planar map the pane's coordinates are the map's
 * (L.CRS.Simple, x = X, y = Y); on a geographic map the pane is lon/lat (web Mercator) and planar
 * X, Y go through the map frame's fromPlanar, the frame the fitted layers were last drawn in.
 */
export class MapView {
  /** The frame the fitted layers were last drawn in (planar X, Y -> map coordinates). */
  frame: MapFrame | undefined;

  constructor(
    readonly map: L.Map,
    /** A geographic map (lon/lat, EPSG:3857) rather than a planar one (L.CRS.Simple). */
    readonly geographic: boolean,
  ) {}

  /** A planar map point as a pane position (through the map frame on a geographic map). */
  toLatLng(X: number, Y: number): L.LatLng {
    if (!this.geographic || !this.frame) return ll(X, Y);
    const [lon, lat] = this.frame.fromPlanar(X, Y);
    return L.latLng(lat, wrapNear(lon, this.map.getCenter().lng));
  }

  /** Interleaved planar X, Y as interleaved pane (lng, lat) positions, for the points layers. */
  paneXY(xy: Float64Array): Float64Array {
    if (!this.geographic || !this.frame) return xy;
    const tolerance = DRAW_TOLERANCE_PX * metresPerPixel(this.map);
    return lonLatInto(this.frame, xy, new Float64Array(xy.length), this.map.getCenter().lng, tolerance);
  }

  /** Planar X, Y pairs as a line of pane positions. */
  line(xy: Float64Array): L.LatLng[] {
    const pts: L.LatLng[] = [];
    for (let i = 0; i + 1 < xy.length; i += 2) pts.push(this.toLatLng(xy[i]!, xy[i + 1]!));
    return pts;
  }

  /** The pointer in lon/lat, and in the projected frame once one is drawn. */
  geoReadout(at: L.LatLng): string {
    const w = at.wrap();
    const text = `lon ${w.lng.toFixed(5)}, lat ${w.lat.toFixed(5)}`;
    if (!this.frame) return text;
    const [X, Y] = this.frame.toPlanar([w.lng, w.lat]);
    return Number.isFinite(X) && Number.isFinite(Y) ? `${text}  ·  X ${X.toFixed(0)}, Y ${Y.toFixed(0)}` : text;
  }

  /** Map coordinates ([X, Y] planar, [lon, lat] geographic) as a pane position. */
  latLngOf(c: MapCoord): L.LatLng {
    return ll(c[0], c[1]);
  }

  /** The map coordinates under a pane position (lon wrapped to [-180, 180] on a geographic map). */
  coordAt(at: L.LatLng): [number, number] {
    if (!this.geographic) return [at.lng, at.lat];
    const w = at.wrap();
    return [w.lng, w.lat];
  }

  /** The pane's world, for the strips' mappings: planar, or web Mercator with longitudes near the view's. */
  paneWorld(): PaneWorld {
    return { geographic: this.geographic, lonRef: this.map.getCenter().lng };
  }
}
