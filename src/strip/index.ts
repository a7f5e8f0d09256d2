export * from "./frame";
export * from "./clock";
