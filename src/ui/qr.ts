/**
 * The QR code of the projected state, for students to scan in the lecture
 * hall and open exactly that scene on their phones. Encoded by uqr (unjs,
 * no dependencies, runs anywhere); drawn here as one SVG path built with the
 * DOM (no markup parsed, so it works under the Content Security Policy).
 */
import { encode } from 'uqr';

/** The modules of the QR code of `text` as an SVG path in module units, with a quiet zone of 4. */
export function qrPath(text: string): { size: number; d: string; version: number } {
  // ECC level L: a permalink is long, and a projected code is large and clean
  const qr = encode(text, { ecc: 'L', border: 4 });
  let d = '';
  for (let y = 0; y < qr.size; y++) {
    for (let x = 0; x < qr.size; x++) {
      if (!qr.data[y][x]) continue;
      // runs of dark modules in a row as one rectangle
      let run = 1;
      while (x + run < qr.size && qr.data[y][x + run]) run++;
      d += `M${x} ${y}h${run}v1h-${run}z`;
      x += run - 1;
    }
  }
  return { size: qr.size, d, version: qr.version };
}

const SVG = 'http://www.w3.org/2000/svg';

/** An SVG element showing the QR code of `text` (dark on white, crisp at any size). */
export function qrSvg(doc: Document, text: string, label: string): SVGSVGElement {
  const { size, d, version } = qrPath(text);
  const svg = doc.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', `0 0 ${size} ${size}`);
  svg.setAttribute('shape-rendering', 'crispEdges');
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', label);
  svg.dataset.version = String(version);
  svg.classList.add('qr-code');
  const bg = doc.createElementNS(SVG, 'rect');
  bg.setAttribute('width', String(size));
  bg.setAttribute('height', String(size));
  bg.setAttribute('fill', '#fff');
  const path = doc.createElementNS(SVG, 'path');
  path.setAttribute('d', d);
  path.setAttribute('fill', '#000');
  svg.append(bg, path);
  return svg;
}
