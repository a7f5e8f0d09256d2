/** A status line as the app's (#tool-status): what it shows now, and every text said on it. */
import type { TracksStatus } from "../../../src/ui/tracks/project-tracks";

export function statusLine(): TracksStatus & {
  readonly said: [string, boolean][];
  readonly shows: { text: string; problem: boolean };
} {
  const said: [string, boolean][] = [];
  const shows = { text: "", problem: false };
  return {
    said,
    shows,
    say(text, problem) {
      said.push([text, problem]);
      Object.assign(shows, { text, problem });
    },
    takeBack(text, instead) {
      if (shows.text === text) Object.assign(shows, { text: instead, problem: false });
    },
  };
}
