/** The two-pass sample with a third pass still being set up: its refused fit costs its own floes' legs, not A's and B's. */
import { readFileSync } from "node:fs";
import type { Project, Strip } from "../src/state";
import { expect, settled, test } from "./fixtures";

const truth = JSON.parse(readFileSync("public/samples/chukchi-two-pass/truth.json", "utf8")) as {
  legs: { floe: string }[];
};

type HistoryApp = { unbend: { history: { run(label: string, f: (p: Project) => Project): void } } };

test("a third strip whose fit is refused: A's and B's legs stay, the status line names the strip and why", async ({
  page,
}) => {
  await page.goto("/?sample=chukchi-two-pass");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
  const legs = page.locator("#tracks-table tbody tr");
  const status = page.locator("#tool-status");
  await expect(legs).toHaveCount(truth.legs.length);
  /**
   * Strip C on the project, after the others (in place of the one there): B a day later (its
   * film, floes and clock), with the first `controls` of B's controls.
   */
  const run = (label: string, controls: number) =>
    page.evaluate(
      ({ label, controls }) =>
        (window as unknown as HistoryApp).unbend.history.run(label, (p) => {
          const others = p.others!.after.filter((s) => s.strip.id !== "C");
          const B = others.at(-1)! as Strip;
          const later = (time: string) => time.replace("2024-04-17", "2024-04-18");
          const time = B.strip.time;
          const C: Strip = {
            ...B,
            strip: {
              ...B.strip,
              id: "C",
              name: "Pass C, 18 April 2024",
              ...(time && "marks" in time
                ? { time: { marks: time.marks.map((m) => ({ ...m, time: later(m.time) })) } }
                : {}),
            },
            controls: B.controls.slice(0, controls),
            targets: B.targets.map((t) => (t.time !== undefined ? { ...t, time: later(t.time) } : t)),
          };
          return { ...p, others: { before: p.others!.before, after: [...others, C] } };
        }),
      { label, controls },
    );
  // One control on C: too few to fit.
  await run("add pass C", 1);
  await expect(page.locator(".unbend-strips-list")).toContainText("Pass C, 18 April 2024");
  await expect(status).toContainText(
    `The floes' tracks leave out ${truth.legs.length} sightings, and the legs that need them: ` +
      `strip Pass C, 18 April 2024 (its ${truth.legs.length} sightings): need at least 2 enabled controls, got 1.`,
  );
  await expect(legs).toHaveCount(truth.legs.length);
  await expect(page.locator("#map-pane .unbend-drift-head")).toHaveCount(truth.legs.length);
  const heads = await page.locator("#tracks-table thead th").allTextContents();
  const strips = await legs.evaluateAll(
    (trs, [from, to]) => trs.map((tr) => `${tr.children[from!]?.textContent}-${tr.children[to!]?.textContent}`),
    [heads.indexOf("from strip"), heads.indexOf("to strip")],
  );
  expect(new Set(strips)).toEqual(new Set(["A-B"]));
  // Given all of B's controls, C fits: each floe's second leg, B to C, is there too.
  await run("give pass C its controls", 9);
  await expect(legs).toHaveCount(2 * truth.legs.length);
  // Nothing said since: the status line no longer says C is left out.
  await expect(status).toHaveText("The floes' tracks leave no sighting out now.");
  await expect(status).not.toHaveClass(/unbend-error/);
});
