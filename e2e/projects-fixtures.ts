/** What the projects' browser tests share: the project on the page, the Projects list's rows, two small images. */
import type { Page } from "@playwright/test";
import type { Project } from "../src/state";
import { png } from "./image-files";

/** The page's current project, as plain data. */
export const current = (page: Page) =>
  page.evaluate(
    () =>
      JSON.parse(
        JSON.stringify((window as unknown as { unbend: { history: { current: unknown } } }).unbend.history.current),
      ) as Project,
  );

/** A row of the Projects list by the project's name. */
export const listed = (page: Page, name: string) =>
  page.locator("#projects-table tbody tr").filter({ has: page.locator("td.unbend-project-name", { hasText: name }) });
export const names = (page: Page) => page.locator("#projects-table td.unbend-project-name");

export const STRIP = png(120, 40, (c, r) => (c < 60 ? [40, 40, 40] : [200, 200 - r, 200]));
export const MAP = png(80, 60, (c) => (c < 40 ? [20, 90, 160] : [230, 230, 210]));
