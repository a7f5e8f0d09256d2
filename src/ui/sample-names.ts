/** The bundled samples' names, for the projects list: in the first load, their readers fetched with the samples. */

export const LING1978_NAME = "Ling 1978, Alaska";

/** The two-pass sample's name in the list (sample.json's own). */
export const TWO_PASS_NAME = "Chukchi, two passes";
