import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { presetState, Store, type AppState } from '../../../src/ui/state';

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
