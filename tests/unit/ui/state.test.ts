import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { lightNameIn, presetState, Store, type AppState } from '../../../src/ui/state';
import { presets } from '../../../src/scene/presets';

// In Node there is no requestAnimationFrame: the store falls back to a 16 ms timer, which fake timers drive.
describe('Store.updateSoon: one update per frame however many events arrive', () => {
  beforeEach(() => { vi.useFakeTimers(); });
  afterEach(() => { vi.useRealTimers(); });

  const fresh = () => {
    const store = new Store(presetState('sphere', null, 'de'));
    const seen: AppState[] = [];
    store.subscribe((s) => seen.push(s));
    return { store, seen };
  };

  it('coalesces a flood of changes with one key into one update with the last value', () => {
    const { store, seen } = fresh();
    for (let i = 1; i <= 1000; i++) store.updateSoon('n', (d) => { d.material.n = i; });
    expect(seen).toHaveLength(0);
    expect(store.pending).toBe(true);
    vi.advanceTimersByTime(16);
    expect(seen).toHaveLength(1);
    expect(store.state.material.n).toBe(1000);
    expect(store.pending).toBe(false);
    vi.advanceTimersByTime(100);
    expect(seen).toHaveLength(1);
  });

  it('applies different keys together, in the order of their last change', () => {
    const { store, seen } = fresh();
    const order: string[] = [];
    store.updateSoon('a', () => { order.push('a1'); });
    store.updateSoon('b', () => { order.push('b'); });
    store.updateSoon('a', () => { order.push('a2'); });
    vi.advanceTimersByTime(16);
    expect(order).toEqual(['b', 'a2']);
    expect(seen).toHaveLength(1);
  });

  it('lets update() take the queued changes first and cancel the frame; replace() drops them', () => {
    const { store, seen } = fresh();
    store.updateSoon('n', (d) => { d.material.n = 7; });
    store.update((d) => { d.material.n += 1; });
    expect(store.state.material.n).toBe(8);
    expect(seen).toHaveLength(1);
    vi.advanceTimersByTime(50);
    expect(seen).toHaveLength(1);
    store.updateSoon('n', (d) => { d.material.n = 99; });
    const next = presetState('sphere', null, 'de');
    store.replace(next);
    vi.advanceTimersByTime(50);
    expect(store.state).toBe(next);
    expect(store.state.material.n).not.toBe(99);
    expect(store.replacements).toBe(1);
  });

  it('keeps the previous state apart from the new one (a listener sees both)', () => {
    const { store } = fresh();
    const before = store.state;
    const n0 = before.material.n;
    store.update((d) => { d.material.n = n0 + 5; d.lights[0].position[0] = 123; });
    expect(before.material.n).toBe(n0);
    expect(before.lights[0].position[0]).not.toBe(123);
  });
});

describe('light names follow the language where the app gave them', () => {
  it('translates the numbered names and the colours both ways, and keeps a name of the user\'s own', () => {
    expect(lightNameIn('Licht 1', 'en')).toBe('Light 1');
    expect(lightNameIn('Light 12', 'de')).toBe('Licht 12');
    expect(lightNameIn('Licht 3', 'de')).toBe('Licht 3');
    expect(lightNameIn('Grün', 'en')).toBe('Green');
    expect(lightNameIn('Blue', 'de')).toBe('Blau');
    for (const own of ['Lampe A', 'Licht', 'Licht 0', 'Licht 1a', 'Light 1 ', 'rot', 'Licht 1234', '']) {
      expect(lightNameIn(own, 'en')).toBe(own);
      expect(lightNameIn(own, 'de')).toBe(own);
    }
  });

  it('gives every preset its light names in the language it is opened in', () => {
    for (const name of Object.keys(presets) as Array<keyof typeof presets>) {
      const de = presetState(name, null, 'de').lights.map((l) => l.name);
      const en = presetState(name, null, 'en').lights.map((l) => l.name);
      expect(de.length).toBeGreaterThan(0);
      expect(en.map((n) => lightNameIn(n, 'de'))).toEqual(de);
      for (const n of en) expect(n, `${name}: an English light name`).toMatch(/^(Light \d+|Red|Green|Blue)$/);
    }
  });
});
