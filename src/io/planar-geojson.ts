/** Why a planar map cannot be GeoJSON, apart from the writer: the page says it beside the menu's item before fetching the writer. */

/** Why a planar map cannot be written as GeoJSON (also the command line's message). */
export const PLANAR_GEOJSON =
  "GeoJSON needs longitude and latitude (RFC 7946), and a planar map has no geographic reference: export CSV instead";
