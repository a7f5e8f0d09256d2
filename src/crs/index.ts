export * from "./frame";
export * from "./lonlat-grid";
