/** A change of the map's setup: proj4 on demand, refused setups said, what a switch of kind removes. */
import { loadProjections, projectionsLoaded } from "../../crs";
import {
  kindSwitchProblem,
  mapSetupProblem,
  setMap,
  switchMapClearing,
  type Command,
  type MapSetup,
  type Project,
} from "../../state";
import type { MapSetupHandlers, MapSetupPanel } from "./map-setup";

/** What a change of map setup reads, runs and says. */
export interface MapSetupHost {
  project(): Project;
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
}

/**
 * A geographic map needs proj4, which loads on demand: true when it is not there yet, in which
 * case it is fetched and `then` runs once it is, or the failure is said and `failed` runs.
 */
export function needsProjections(
  next: MapSetup,
  say: MapSetupHost["say"],
  then: () => void,
  failed?: () => void,
): boolean {
  if (next.kind !== "geographic" || projectionsLoaded()) return false;
  say("Loading the projection library…");
  loadProjections().then(then, (e: unknown) => {
    say(
      `The projection library could not be loaded (${e instanceof Error ? e.message : String(e)}); the map is unchanged.`,
      true,
    );
    failed?.();
  });
  return true;
}

/**
 * The map setup panel's changes as commands. A setup the project cannot take is said and changes
 * nothing; a change of kind that clears the controls says what it removed. A change of kind the
 * controls are in the way of is refused at once; any other geographic setup waits for proj4: the
 * panel (got when needed: it is made with these) is asked again (`retry`) once it is here, or
 * shows the project as it is (`showProject`) when it cannot come.
 */
export function mapSetupChanges(
  host: MapSetupHost,
  panel: () => Pick<MapSetupPanel, "retry" | "showProject">,
): MapSetupHandlers {
  const say = (text: string, problem?: boolean) => host.say(text, problem);
  const onSwitchClearing = (next: MapSetup, label: string): void => {
    if (needsProjections(next, say, () => onSwitchClearing(next, label))) return;
    const n = host.project().controls.length;
    host.run(label, switchMapClearing(next));
    say(
      `Now a ${next.kind} map; removed ${n} control${n === 1 ? "" : "s"} and the true positions. Ctrl+Z brings them back.`,
    );
  };
  return {
    onMap: (next, label) => {
      // Controls in the way: refused at once, without waiting for proj4, which would not change that.
      const stranded = kindSwitchProblem(host.project(), next);
      const waits = () =>
        needsProjections(
          next,
          say,
          () => panel().retry(),
          () => panel().showProject(),
        );
      if (!stranded && waits()) return undefined;
      const why = stranded ?? mapSetupProblem(host.project(), next);
      if (why) say(why, true);
      else host.run(label, setMap(next));
      return why;
    },
    onSwitchClearing,
  };
}
