// @vitest-environment node
import { describe, expect, it } from 'vitest';
import { LabelPlacer, overlaps, type Box } from '../../../src/ui/labels';

/** A minimal SVG stand-in: the placer only creates text elements and sets attributes. */
function fakeSvg() {
  const children: Array<{ attrs: Record<string, string>; style: Record<string, string>; textContent: string }> = [];
  (globalThis as { document?: unknown }).document = {
    createElementNS: () => {
      const e = { attrs: {} as Record<string, string>, style: {} as Record<string, string>, textContent: '', setAttribute(k: string, v: string) { this.attrs[k] = v; } };
      return e;
    },
  };
  return { svg: { append: (e: (typeof children)[number]) => children.push(e) } as unknown as SVGElement, children };
}

describe('LabelPlacer', () => {
  it('gives arrows that end at one spot labels that do not overlap, nor the marks', () => {
    const { svg } = fakeSvg();
    const placer = new LabelPlacer(400, 300, 17);
    const from: [number, number] = [200, 200];
    const tips: Array<[number, number]> = [[260, 140], [261, 141], [262, 139], [140, 140], [200, 120]];
    placer.block(from[0], from[1], 9);
    for (const t of tips) {
      placer.block(t[0], t[1], 9);
      placer.blockLine(from, t);
    }
    const marks = placer.taken.length;
    ['R1', 'V', 'R2', 'L1', 'N'].forEach((text, i) => placer.place(svg, text, 'arrow-label', from, tips[i]));
    const labels = placer.taken.slice(marks);
    for (let i = 0; i < labels.length; i++) {
      for (let j = i + 1; j < labels.length; j++) expect(overlaps(labels[i], labels[j])).toBe(false);
      for (const m of placer.taken.slice(0, marks)) expect(overlaps(labels[i], m)).toBe(false);
      const b: Box = labels[i];
      expect(b.x >= 0 && b.y >= 0 && b.x + b.width <= 400 && b.y + b.height <= 300).toBe(true);
    }
  });
  it('puts an unhindered label just beyond its arrow tip', () => {
    const { svg, children } = fakeSvg();
    const placer = new LabelPlacer(400, 300, 20);
    placer.place(svg, 'N', 'arrow-label', [200, 200], [200, 100]);
    const y = Number(children[0].attrs.y), x = Number(children[0].attrs.x);
    expect(y).toBeLessThan(100);
    expect(y).toBeGreaterThan(60);
    expect(Math.abs(x - 3 + 0.5 * placer.boxOf('N', 0, 0).width - 200)).toBeLessThan(2);
    expect(children[0].style.fontSize).toBe('20px');
  });
});
