export * from "./frame";
