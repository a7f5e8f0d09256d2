export * from "./project";
export * from "./commands";
export * from "./history";
export * from "./project-file";
export * from "./autosave";
export * from "./map-setup";
export * from "./image-commands";
export * from "./raster-bounds";
