// The player's controls: play/pause, replay, steps, loop, speed and the timeline with one mark per
// sign, and what they say (the time label, the timeline's spoken value, the player status on play,
// pause and end). The words are plain functions (tests/unit/app/transport.test.ts); setupTransport
// only wires them to the page's elements.
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Playback, PlaybackDetail } from '../player/playback.ts';

/** Example: timeText(50, 100, 25) → '2.00 s · frame 51/100'. */
export function timeText(frame: number, frameCount: number, frameRate: number): string {
  return `${(frame / frameRate).toFixed(2)} s · frame ${frame + 1}/${frameCount}`;
}

/** The timeline's aria-valuetext: the frame, and the sign it falls in when there is one. */
export function timelineValueText(frame: number, frameCount: number, sign: number, gloss: string): string {
  return `frame ${frame + 1} of ${frameCount}${gloss ? `, sign ${sign + 1}: ${gloss}` : ''}`;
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
  /** The timeline's range and marks for a new clip; `glossOf(sign)` names each mark. */
  renderTimeline(clip: FbaClip | null, glossOf: (sign: number) => string): void;
  /** The timeline, its spoken value and the time label at a frame. */
  showFrame(frame: number, clip: FbaClip | null, sign: number, gloss: string): void;
}

export function setupTransport(doc: Document, el: TransportElements, playback: Playback): Transport {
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
    playback.pause();
    playback.seek(Number(el.timeline.value));
  });
  for (const type of ['play', 'pause', 'ended'] as const)
    doc.addEventListener(type, (e) => {
      updatePlayButton();
      el.playerStatus.textContent = playbackStatus(type, (e as CustomEvent<PlaybackDetail>).detail.frame);
    });
  return {
    updatePlayButton,
    renderTimeline(clip, glossOf) {
      const count = clip?.frameCount ?? 0;
      el.timeline.max = String(Math.max(0, count - 1));
      el.timeline.disabled = count === 0;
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
    showFrame(frame, clip, sign, gloss) {
      const count = clip?.frameCount ?? 0;
      el.timeline.value = String(frame);
      el.timeline.setAttribute('aria-valuetext', timelineValueText(frame, count, sign, gloss));
      el.time.textContent = timeText(frame, count, clip?.frameRate ?? 25);
    },
  };
}
