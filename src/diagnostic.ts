// What the readers, the synthesis and the dictionary report about their input: one shape for every
// layer, one closed table of codes per layer (code → the severity it is usually reported with), and
// one naming style, `area.kebab-name`. A new code is one row in its layer's table; the type of
// `Diagnostic.code` then admits it, and nothing else. This module imports nothing, so every layer
// can use it without an import cycle.

export type Severity = 'error' | 'warning';

/** The readers of FSW, SWU, SWML and SPML (src/notation/). */
export const NOTATION_DIAGNOSTICS = {
  /** FSW/SWU text longer than MAX_TEXT_LENGTH (src/notation/limits.ts). */
  'text.too-large': 'error',
  /** A symbol outside any sign box that is not punctuation. */
  'sign.bare-symbol': 'error',
  /** A character other than the one the sign grammar expects next. */
  'sign.malformed': 'error',
  /** More symbols in one sign than MAX_SYMBOLS_PER_SIGN; the rest are not read. */
  'sign.too-many-symbols': 'error',
  /** The text ends inside a sign. */
  'sign.truncated': 'error',
  /** A character that starts no sign (A, B, L, M, R or S). */
  'sign.unexpected': 'error',
  /** A sign box corner outside the coordinate range; clamped. */
  'sign.box-range': 'error',
  /** A style string (-C, -P…), skipped. */
  'sign.style-ignored': 'warning',
  /** A symbol key that is not an ISWA 2010 symbol. */
  'symbol.invalid-key': 'error',
  /** A symbol placed outside the coordinate range 250–749. */
  'symbol.coordinate-range': 'error',
  'xml.too-large': 'error',
  'xml.too-deep': 'error',
  'xml.too-many-nodes': 'error',
  'xml.empty': 'error',
  'xml.truncated': 'error',
  'xml.malformed': 'error',
  'xml.multiple-roots': 'error',
  'xml.mismatched-tag': 'error',
  'xml.duplicate-attribute': 'error',
  'xml.missing-attribute': 'error',
  /** A number attribute or text that does not parse (a warning where the value is optional). */
  'xml.bad-number': 'error',
  'xml.text-outside-root': 'error',
  /** An entity reference other than the five XML ones: DTD entities are never expanded. */
  'xml.undefined-entity': 'error',
  /** A DOCTYPE that declares entities: they are neither defined nor expanded. */
  'xml.entity-declaration': 'error',
  'xml.bare-ampersand': 'warning',
  /** A DOCTYPE internal subset, skipped unread. */
  'xml.dtd-ignored': 'warning',
  'xml.misplaced-element': 'warning',
  'xml.unknown-element': 'warning',
  'swml.not-swml': 'error',
  'swml.no-body': 'error',
  'swml.missing-element': 'error',
  'swml.bad-symbol-id': 'error',
  'swml.out-of-range': 'error',
  /** An SSS-1995 shape with no known ISWA symbol (tables/sss1995.ts). */
  'swml.unknown-shape': 'error',
  'swml.unmapped-fill': 'error',
  /** An SSS-1995 shape read through an inferred ISWA symbol. */
  'swml.inferred-shape': 'warning',
  'swml.bad-lane': 'warning',
  'swml.version': 'warning',
  'swml.dialect': 'warning',
  'swml.table-length': 'warning',
  'spml.not-spml': 'error',
  /** An entry whose sign term does not read; the entry stays, without a sign. */
  'spml.bad-term': 'error',
  'spml.no-sign': 'warning',
  /** The closing "… and N more" of a list cut at MAX_DIAGNOSTICS (its `more` says how many). */
  'diagnostics.more': 'error',
} as const satisfies Record<string, Severity>;
export type NotationDiagnosticCode = keyof typeof NOTATION_DIAGNOSTICS;

/** The .bap/.fap readers (src/mpeg4/). */
export const FBA_DIAGNOSTICS = {
  /** The first content line is not `version name frameRate frameCount`. */
  'fba.missing-header': 'error',
  /** A header field does not parse (the others are still used). */
  'fba.bad-header': 'error',
  /** A version the reader does not know; read as the current one. */
  'fba.unknown-version': 'warning',
  /** BAP 3.2: values read as they are, but their angle unit is unconfirmed. */
  'fba.unconfirmed-unit': 'warning',
  /** A mask line with a token count other than 186/296 (BAP) or 68 (FAP). */
  'fba.mask-length': 'error',
  /** A mask token other than 0 or 1 (read as 0). */
  'fba.mask-token': 'error',
  /** A mask line at the end of the text, without its value line. */
  'fba.missing-values': 'error',
  /** A value line with more or fewer tokens than its mask asks for. */
  'fba.value-count': 'error',
  /** A token that is not a 32-bit integer (a finite decimal is rounded, with a warning). */
  'fba.not-integer': 'error',
  /** A viseme/expression value outside its field's range (kept as written). */
  'fba.value-range': 'warning',
  /** A frame number other than the frame's position (0…N−1). */
  'fba.frame-number': 'error',
  /** The header's frame count differs from the frames in the file. */
  'fba.frame-count': 'error',
} as const satisfies Record<string, Severity>;
export type FbaDiagnosticCode = keyof typeof FBA_DIAGNOSTICS;

/** Synthesis (src/interpret/, src/keyframes/): each names its sign in `sign`. */
export const SYNTHESIS_DIAGNOSTICS = {
  /** A symbol the synthesis does not animate, with the reason. */
  'synth.not-animated': 'warning',
  /** A written contact the arm could not reach, with the distance in cm. */
  'synth.contact-miss': 'warning',
  /** A sign whose synthesis threw; it is left out of the clip. */
  'synth.failed': 'error',
  /** Signs past the longest clip (MAX_CLIP_FRAMES) that are not animated. */
  'synth.too-long': 'error',
  /** Gloss words the mouthing cannot pronounce (at most one diagnostic a sign). */
  'mouthing.unknown-word': 'warning',
} as const satisfies Record<string, Severity>;
export type SynthesisDiagnosticCode = keyof typeof SYNTHESIS_DIAGNOSTICS;

/** The dictionary (src/dictionary/). */
export const DICTIONARY_DIAGNOSTICS = {
  /** A character the alphabet has no letter for; it is left out. */
  'fingerspell.unknown-character': 'warning',
} as const satisfies Record<string, Severity>;
export type DictionaryDiagnosticCode = keyof typeof DICTIONARY_DIAGNOSTICS;

export type DiagnosticCode = NotationDiagnosticCode | FbaDiagnosticCode | SynthesisDiagnosticCode | DictionaryDiagnosticCode;

export interface Diagnostic {
  severity: Severity;
  code: DiagnosticCode;
  message: string;
  /** 0-based index of the sign the diagnostic is about (synthesis; shown to people as sign + 1). */
  sign?: number;
  /** 0-based character offset into the input text. */
  offset?: number;
  /** 1-based line and column. */
  line?: number;
  column?: number;
  /** On a `diagnostics.more` entry: how many diagnostics it stands for. */
  more?: number;
}
