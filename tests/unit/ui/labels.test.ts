// @vitest-environment node
import { describe, expect, it } from 'vitest';
import { edgePoint, fitCaption, LabelPlacer, overlaps, type Box } from '../../../src/ui/labels';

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
  it('moves a long label at the edge into the view rather than out of it, still clear of the marks', () => {
    const { svg, children } = fakeSvg();
    // a view not much wider than the label and a mark at its left edge: no spot tried near the
    // mark is inside, some shifted into the view are free
    const placer = new LabelPlacer(164, 260, 17);
    placer.block(4, 120, 15);
    placer.blockLine([4, 120], [100, 120]);
    placer.place(svg, 'Kamera (Auge)', 'eye-label', null, [4, 120]);
    const box = placer.taken[placer.taken.length - 1];
    expect(Number(children[0].attrs.x)).toBe(box.x + 3);
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width).toBeLessThanOrEqual(164);
    expect(box.y).toBeGreaterThanOrEqual(0);
    expect(box.y + box.height).toBeLessThanOrEqual(260);
    expect(placer.taken.slice(0, -1).some((b) => overlaps(b, box))).toBe(false);
  });
  it('draws the short form of a label where the long one finds no free spot inside the view', () => {
    const { svg, children } = fakeSvg();
    const placer = new LabelPlacer(100, 200, 17);
    placer.place(svg, ['Kamera (Auge)', 'Auge'], 'eye-label', null, [50, 100]);
    expect(children[0].textContent).toBe('Auge');
    const wide = new LabelPlacer(300, 200, 17);
    wide.place(svg, ['Kamera (Auge)', 'Auge'], 'eye-label', null, [50, 100]);
    expect(children[1].textContent).toBe('Kamera (Auge)');
  });
  it('keeps a label inside a view so crowded that no spot is free', () => {
    const { svg } = fakeSvg();
    const placer = new LabelPlacer(180, 260, 17);
    for (let y = 5; y < 260; y += 10) placer.blockLine([0, y], [180, y]);
    placer.place(svg, 'Kamera (Auge)', 'eye-label', null, [12, 120]);
    const box = placer.taken[placer.taken.length - 1];
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width).toBeLessThanOrEqual(180);
    expect(box.y).toBeGreaterThanOrEqual(0);
    expect(box.y + box.height).toBeLessThanOrEqual(260);
  });
});

describe('fitCaption', () => {
  const texts = ['Bild der Kamera', 'Kamera'];
  it('keeps the full caption where it fits, the short one where only that fits', () => {
    expect(fitCaption(texts, 200, 13)).toEqual({ text: 'Bild der Kamera', fontSize: 13 });
    // 15 characters at 13 px need about 121 px, 6 need about 48
    expect(fitCaption(texts, 100, 13)).toEqual({ text: 'Kamera', fontSize: 13 });
  });
  it('shrinks the short caption where even that does not fit, and drops it below 9 px', () => {
    const small = fitCaption(texts, 40, 13)!;
    expect(small.text).toBe('Kamera');
    expect(small.fontSize).toBeLessThan(13);
    expect(small.fontSize).toBeGreaterThanOrEqual(9);
    expect(small.fontSize * 0.62 * 6).toBeLessThanOrEqual(40);
    expect(fitCaption(texts, 30, 13)).toBeNull();
    expect(fitCaption(texts, -5, 13)).toBeNull();
    expect(fitCaption([], 100, 13)).toBeNull();
  });
  it('never gives a caption estimated wider than its width', () => {
    for (let w = 0; w < 300; w += 7) for (const px of [13, 22]) {
      const fit = fitCaption(texts, w, px);
      if (fit) expect(fit.fontSize * 0.62 * [...fit.text].length).toBeLessThanOrEqual(w);
    }
  });
});

describe('edgePoint', () => {
  it('is null for a mark inside the view', () => {
    expect(edgePoint([50, 50], [90, 10], 100, 100, 4)).toBeNull();
  });
  it('puts a mark beyond an edge on that edge, on the line from the centre towards it', () => {
    const e = edgePoint([50, 50], [250, 50], 100, 100, 4)!;
    expect(e.at).toEqual([96, 50]);
    expect(e.dir).toEqual([1, 0]);
    const up = edgePoint([50, 50], [50, -500], 100, 100, 4)!;
    expect(up.at).toEqual([50, 4]);
    // a corner direction leaves through the nearer edge, and the point lies on the line
    const c = edgePoint([50, 50], [350, -100], 100, 100, 4)!;
    expect(c.at[0]).toBeCloseTo(96);
    expect(c.at[1]).toBeCloseTo(50 - 46 / 2);
    expect(c.dir[0] * (c.at[1] - 50) - c.dir[1] * (c.at[0] - 50)).toBeCloseTo(0);
  });
  it('moves a point that would fall on the inset back to where its line enters the inset', () => {
    const inset = { x: 60, y: 60, width: 40, height: 40 };
    const e = edgePoint([50, 50], [300, 300], 100, 100, 4, inset)!;
    // the diagonal enters the inset, grown by the margin, at (56, 56)
    expect(e.at[0]).toBeCloseTo(56);
    expect(e.at[1]).toBeCloseTo(56);
    expect(e.dir[0]).toBeCloseTo(Math.SQRT1_2);
    // also from the strip between the inset and the view's edge (the inset reaches to 2 px of it)
    const low = { x: 60, y: 60, width: 38, height: 38 };
    const s = edgePoint([50, 50], [150, 500], 100, 100, 4, low)!;
    expect(s.at[0]).toBeCloseTo(56);
    expect(s.at[1]).toBeCloseTo(77);
    // a line that misses the inset keeps its point on the edge
    expect(edgePoint([50, 50], [-300, 50], 100, 100, 4, inset)!.at).toEqual([4, 50]);
  });
  it('stays inside the view for any far mark, and is never NaN', () => {
    for (const to of [[1e30, 3], [-1e30, -1e30], [50, 1e300]] as Array<[number, number]>) {
      const e = edgePoint([50, 50], to, 100, 100, 4);
      expect(e).not.toBeNull();
      for (const v of e!.at) {
        expect(Number.isFinite(v)).toBe(true);
        expect(v).toBeGreaterThanOrEqual(4 - 1e-9);
        expect(v).toBeLessThanOrEqual(96 + 1e-9);
      }
    }
    expect(edgePoint([50, 50], [NaN, 0], 100, 100, 4)).toBeNull();
    expect(edgePoint([50, 50], [Infinity, 0], 100, 100, 4)).toBeNull();
    expect(edgePoint([50, 50], [500, 0], 6, 6, 4)).toBeNull();
  });
});
