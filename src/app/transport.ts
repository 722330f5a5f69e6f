// The player's controls: play/pause, replay, steps, loop, speed and the timeline with one mark per
// sign, and what they say (the time label, the timeline's spoken value, the player status on play,
// pause and end). The words are plain functions (tests/unit/app/transport.test.ts); setupTransport
// only wires them to the page's elements. While the clip plays, the page is written only where
// what a person sees or hears changes: the time label to a tenth of a second, the timeline's
// spoken value when the sign changes; paused, both give the exact frame (tests/e2e/frame-writes.spec.ts).
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Playback, PlaybackDetail } from '../player/playback.ts';

/** The time label: paused, the exact frame; playing, the seconds to a tenth (the frame number
 * would change 25 times a second, too fast to read). Examples: timeText(50, 100, 25) →
 * '2.00 s · frame 51/100'; timeText(50, 100, 25, true) → '2.0 s'. */
export function timeText(frame: number, frameCount: number, frameRate: number, playing = false): string {
  const seconds = frame / frameRate;
  return playing ? `${seconds.toFixed(1)} s` : `${seconds.toFixed(2)} s · frame ${frame + 1}/${frameCount}`;
}

/** The timeline's aria-valuetext: paused, the frame and the sign it falls in when there is one;
 * playing, only the sign, so that a screen reader on the slider is not handed a new value 25 times
 * a second. Examples: timelineValueText(9, 40, 1, 'NAME') → 'frame 10 of 40, sign 2: NAME';
 * timelineValueText(9, 40, 1, 'NAME', true) → 'playing, sign 2: NAME'. */
export function timelineValueText(frame: number, frameCount: number, sign: number, gloss: string, playing = false): string {
  const inSign = gloss ? `sign ${sign + 1}: ${gloss}` : '';
  if (playing) return inSign ? `playing, ${inSign}` : 'playing';
  return `frame ${frame + 1} of ${frameCount}${inSign ? `, ${inSign}` : ''}`;
}

/** The player status when playback starts, pauses or ends. */
export function playbackStatus(type: 'play' | 'pause' | 'ended', frame: number): string {
  return type === 'play' ? 'Playing.' : type === 'pause' ? `Paused at frame ${frame + 1}.` : 'Finished.';
}

/** Timeline marks drawn at most (a longer clip gets no more DOM than this). */
const MARKS_MAX = 2000;
/** Up to this many signs, each mark also shows its gloss as text. */
const LABELLED_MARKS = 30;

/** One mark per sign span: left and width in % of the timeline, whose last frame is frameCount - 1. */
export function markPlacement(span: { start: number; end: number }, frameCount: number): { left: number; width: number } {
  const last = Math.max(1, frameCount - 1);
  return { left: (span.start / last) * 100, width: (Math.max(1, span.end - 1 - span.start) / last) * 100 };
}

export interface TransportElements {
  play: HTMLButtonElement;
  replay: HTMLElement;
  stepBack: HTMLElement;
  stepForward: HTMLElement;
  loop: HTMLInputElement;
  speed: HTMLSelectElement;
  timeline: HTMLInputElement;
  marks: HTMLElement;
  time: HTMLElement;
  playerStatus: HTMLElement;
}

export interface Transport {
  /** The play button says Play or Pause as playback is. */
  updatePlayButton(): void;
  /** The timeline's range for a new clip (what its first frame needs). */
  renderTimeline(clip: FbaClip | null): void;
  /** The timeline's marks, one per sign with its gloss (after the clip's first frame). */
  renderMarks(clip: FbaClip | null): void;
  /** The timeline, its spoken value and the time label at the playback's frame, each written only
   * when it changes. */
  showFrame(): void;
}

/** `glossOf(sign)` names the signs: the timeline's marks and its spoken value. */
export function setupTransport(doc: Document, el: TransportElements, playback: Playback, glossOf: (sign: number) => string): Transport {
  // Each is written only when it differs from what the page has. The label is one text node whose
  // data changes (no node made per write).
  const label = doc.createTextNode(el.time.textContent ?? '');
  el.time.replaceChildren(label);
  const showFrame = () => {
    const { frame, clip, sign, playing } = playback;
    const count = clip?.frameCount ?? 0;
    const value = String(frame);
    if (value !== el.timeline.value) el.timeline.value = value;
    const valueText = timelineValueText(frame, count, sign, sign >= 0 ? glossOf(sign) : '', playing);
    if (valueText !== el.timeline.getAttribute('aria-valuetext')) el.timeline.setAttribute('aria-valuetext', valueText);
    const time = timeText(frame, count, clip?.frameRate ?? 25, playing);
    if (time !== label.data) label.data = time;
  };
  const updatePlayButton = () => {
    el.play.textContent = playback.playing ? 'Pause' : 'Play';
    el.play.setAttribute('aria-label', playback.playing ? 'Pause' : 'Play');
  };
  el.play.addEventListener('click', () => (playback.playing ? playback.pause() : playback.play()));
  el.replay.addEventListener('click', () => playback.replay());
  el.stepBack.addEventListener('click', () => playback.step(-1));
  el.stepForward.addEventListener('click', () => playback.step(1));
  el.loop.addEventListener('change', () => (playback.loop = el.loop.checked));
  el.speed.addEventListener('change', () => (playback.speed = Number(el.speed.value)));
  el.timeline.addEventListener('input', () => {
    const frame = Number(el.timeline.value); // read first: the pause puts the frame shown back
    playback.pause();
    playback.seek(frame);
  });
  for (const type of ['play', 'pause', 'ended'] as const)
    doc.addEventListener(type, (e) => {
      updatePlayButton();
      el.playerStatus.textContent = playbackStatus(type, (e as CustomEvent<PlaybackDetail>).detail.frame);
      showFrame(); // the words for playing, or the exact frame
    });
  return {
    updatePlayButton,
    renderTimeline(clip) {
      const count = clip?.frameCount ?? 0;
      el.timeline.max = String(Math.max(0, count - 1));
      el.timeline.disabled = count === 0;
    },
    renderMarks(clip) {
      const count = clip?.frameCount ?? 0;
      const spans = clip?.spans ?? [];
      el.marks.replaceChildren(
        ...spans.slice(0, MARKS_MAX).map((s) => {
          const mark = doc.createElement('span');
          mark.className = 'mark';
          const { left, width } = markPlacement(s, count);
          mark.style.left = `${left}%`;
          mark.style.width = `${width}%`;
          mark.title = glossOf(s.sign);
          if (spans.length <= LABELLED_MARKS) mark.textContent = glossOf(s.sign);
          return mark;
        }),
      );
    },
    showFrame,
  };
}
