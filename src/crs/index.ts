export * from "./frame";
export * from "./placement";
