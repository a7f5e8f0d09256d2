/** A change of the map's setup: proj4 on demand, refused setups said, what a switch of kind removes. */
import { loadProjections, projectionsLoaded } from "../../crs";
import { mapSetupProblem, setMap, switchMapClearing, type Command, type MapSetup, type Project } from "../../state";
import type { MapSetupHandlers } from "./map-setup";

/** What a change of map setup reads, runs and says. */
export interface MapSetupHost {
  project(): Project;
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
}

/**
 * A geographic map needs proj4, which loads on demand: true when it is not there yet, in which
 * case it is fetched and `then` runs once it is (or the failure is said).
 */
export function needsProjections(next: MapSetup, say: MapSetupHost["say"], then: () => void): boolean {
  if (next.kind !== "geographic" || projectionsLoaded()) return false;
  say("Loading the projection library…");
  loadProjections().then(then, (e: unknown) =>
    say(
      `The projection library could not be loaded (${e instanceof Error ? e.message : String(e)}); the map is unchanged.`,
      true,
    ),
  );
  return true;
}

/**
 * The map setup panel's changes as commands. A setup the project cannot take is said and changes
 * nothing; a change of kind that clears the controls says what it removed. A geographic setup
 * waits for proj4: the panel is asked again (`retry`) once it is here.
 */
export function mapSetupChanges(host: MapSetupHost, retry: () => void): MapSetupHandlers {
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
      if (needsProjections(next, say, retry)) return undefined;
      const why = mapSetupProblem(host.project(), next);
      if (why) say(why, true);
      else host.run(label, setMap(next));
      return why;
    },
    onSwitchClearing,
  };
}
