export * from "./frame";
export * from "./lonlat-grid";
export * from "./placement";
