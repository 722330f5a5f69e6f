// A sign drawn as SVG with the SignWriting fonts, built node by node from a read sign: no markup
// string is ever parsed, so nothing a dictionary or a user wrote can become an element or an
// event handler. Same drawing as font-ttf's signSvg (its glyph characters and 30 px font size),
// minus its invisible copy of the FSW text and its inline styles (a CSP without 'unsafe-inline'
// would drop those). The fonts come in chunks (fonts.ts): a picture stays hidden, keeping its
// place, until its glyphs' chunks have arrived, so no fallback glyph or empty box is ever shown.
import { fsw as ttf } from '@sutton-signwriting/font-ttf';
import type { Sign } from '../notation/types.ts';
import { loadSignGlyphs, signGlyphsReady } from './fonts.ts';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** Example: signPicture(parseFsw('M518x529S14c20481x471').signs[0]) → <svg width="37" height="58" viewBox="481 471 37 58">… */
export function signPicture(sign: Sign): SVGSVGElement {
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('aria-hidden', 'true');
  if (sign.symbols.length === 0) {
    svg.setAttribute('width', '1');
    svg.setAttribute('height', '1');
    return svg;
  }
  // FSW units: the box runs from the symbols' top-left-most corner to the sign's max corner.
  let minX = sign.max[0];
  let minY = sign.max[1];
  for (const s of sign.symbols) {
    minX = Math.min(minX, s.x);
    minY = Math.min(minY, s.y);
  }
  const width = sign.max[0] - minX;
  const height = sign.max[1] - minY;
  svg.setAttribute('width', String(width));
  svg.setAttribute('height', String(height));
  svg.setAttribute('viewBox', `${minX} ${minY} ${width} ${height}`);
  for (const s of sign.symbols) {
    const g = document.createElementNS(SVG_NS, 'g');
    g.setAttribute('transform', `translate(${s.x},${s.y})`);
    g.append(glyph('sym-fill', 'white', 'SuttonSignWritingFill', ttf.symbolFill(s.key)), glyph('sym-line', 'black', 'SuttonSignWritingLine', ttf.symbolLine(s.key)));
    svg.append(g);
  }
  if (!signGlyphsReady([sign])) {
    // presentation attribute (allowed under style-src 'self'); a chunk that failed still shows the
    // picture, as the browser draws it without that chunk
    svg.setAttribute('visibility', 'hidden');
    const show = () => svg.removeAttribute('visibility');
    void loadSignGlyphs([sign]).then(show, show);
  }
  return svg;
}

function glyph(className: string, fill: string, family: string, char: string): SVGTextElement {
  const text = document.createElementNS(SVG_NS, 'text');
  text.setAttribute('class', className);
  text.setAttribute('fill', fill);
  // presentation attributes, not a style attribute: allowed under style-src 'self'
  text.setAttribute('font-family', family);
  text.setAttribute('font-size', '30');
  text.setAttribute('pointer-events', 'none');
  text.textContent = char;
  return text;
}
