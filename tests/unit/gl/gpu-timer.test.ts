import { describe, expect, it } from 'vitest';
import { GpuTimer } from '../../../src/gl/gpu-timer';

const TIME_ELAPSED = 0x88bf, DISJOINT = 0x8fbb, CURRENT_QUERY = 0x8865, RESULT = 0x8866, AVAILABLE = 0x8867;

/** Just enough of a WebGL2 context with EXT_disjoint_timer_query_webgl2 to drive the timer: queries done when the test says. */
function fakeContext(withExtension = true) {
  let next = 1;
  const state = { current: null as { id: number } | null, disjoint: false, done: new Map<number, number>(), live: new Set<number>(), errors: [] as string[] };
  const gl = {
    CURRENT_QUERY, QUERY_RESULT: RESULT, QUERY_RESULT_AVAILABLE: AVAILABLE,
    getExtension: (name: string) => (withExtension && name === 'EXT_disjoint_timer_query_webgl2' ? { TIME_ELAPSED_EXT: TIME_ELAPSED, GPU_DISJOINT_EXT: DISJOINT } : null),
    createQuery: () => {
      const q = { id: next++ };
      state.live.add(q.id);
      return q;
    },
    deleteQuery: (q: { id: number }) => state.live.delete(q.id),
    getQuery: (target: number, pname: number) => (target === TIME_ELAPSED && pname === CURRENT_QUERY ? state.current : null),
    beginQuery: (_t: number, q: { id: number }) => {
      if (state.current) state.errors.push('nested beginQuery');
      state.current = q;
    },
    endQuery: () => {
      if (!state.current) state.errors.push('endQuery without a query');
      state.current = null;
    },
    getParameter: (p: number) => (p === DISJOINT ? state.disjoint : null),
    getQueryParameter: (q: { id: number }, p: number) => (p === AVAILABLE ? state.done.has(q.id) : state.done.get(q.id)),
  };
  return { gl: gl as unknown as WebGL2RenderingContext, state };
}

describe('GpuTimer: the GPU time of frames, read when it comes in', () => {
  it('hands over results oldest first, in ms, only once each has come in', () => {
    const { gl, state } = fakeContext();
    const timer = new GpuTimer<string>(gl);
    expect(timer.available).toBe(true);
    for (const tag of ['a', 'b', 'c']) {
      expect(timer.begin()).toBe(true);
      timer.end(tag);
    }
    const got: Array<[number, string]> = [];
    timer.poll((ms, tag) => got.push([ms, tag]));
    expect(got).toEqual([]);
    // the second is done before the first: nothing is handed over out of order
    state.done.set(2, 7e6);
    timer.poll((ms, tag) => got.push([ms, tag]));
    expect(got).toEqual([]);
    state.done.set(1, 12.5e6);
    timer.poll((ms, tag) => got.push([ms, tag]));
    expect(got).toEqual([[12.5, 'a'], [7, 'b']]);
    expect(timer.outstanding).toBe(1);
    // read queries are deleted
    expect([...state.live]).toEqual([3]);
    expect(state.errors).toEqual([]);
  });

  it('drops every result in flight when the GPU reports a disjoint', () => {
    const { gl, state } = fakeContext();
    const timer = new GpuTimer<number>(gl);
    for (let i = 0; i < 3; i++) {
      timer.begin();
      timer.end(i);
    }
    state.done.set(1, 5e6);
    state.disjoint = true;
    const got: number[] = [];
    timer.poll((ms) => got.push(ms));
    expect(got).toEqual([]);
    expect(timer.outstanding).toBe(0);
    expect(state.live.size).toBe(0);
  });

  it('does not nest inside a query someone else runs, nor wait for more than maxInFlight results', () => {
    const { gl, state } = fakeContext();
    const timer = new GpuTimer<number>(gl);
    // a benchmark timing the whole frame
    state.current = { id: 99 };
    expect(timer.begin()).toBe(false);
    timer.end(0);
    state.current = null;
    expect(timer.outstanding).toBe(0);
    for (let i = 0; i < timer.maxInFlight; i++) {
      expect(timer.begin()).toBe(true);
      timer.end(i);
    }
    // a GPU that never answers: no more queries are made
    expect(timer.begin()).toBe(false);
    expect(state.live.size).toBe(timer.maxInFlight);
    timer.release();
    expect(state.live.size).toBe(0);
    expect(state.errors).toEqual([]);
  });

  it('without the extension it times nothing and says so', () => {
    const { gl, state } = fakeContext(false);
    const timer = new GpuTimer<number>(gl);
    expect(timer.available).toBe(false);
    expect(timer.begin()).toBe(false);
    timer.end(1);
    timer.poll(() => { throw new Error('no result expected'); });
    expect(state.live.size).toBe(0);
  });
});
