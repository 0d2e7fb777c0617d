/**
 * How long the GPU took for a frame, where the context can say:
 * EXT_disjoint_timer_query_webgl2 (Chromium on most GPUs and on SwiftShader;
 * not Safari, and Firefox only behind a setting). Script alone cannot tell:
 * where the GPU process draws the frame later (Chromium's GPU path), the time
 * from a draw to the next animation frame stays one refresh while the GPU
 * falls behind.
 *
 * A query's result comes in a frame or more later; `poll` hands over the ones
 * that came in, oldest first, each with the tag given at `end`. When the GPU
 * reports a disjoint (its clock jumped: a power state, another context),
 * every result in flight is dropped rather than believed.
 */
interface TimerQueryExt {
  readonly TIME_ELAPSED_EXT: number;
  readonly GPU_DISJOINT_EXT: number;
}

export class GpuTimer<Tag> {
  private readonly ext: TimerQueryExt | null;
  private readonly inFlight: Array<{ query: WebGLQuery; tag: Tag }> = [];
  private active: WebGLQuery | null = null;
  /** at most this many results waited for: a GPU that never answers costs a bounded number of queries */
  maxInFlight = 8;

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExt | null;
  }

  /** Whether this context times its frames on the GPU. */
  get available(): boolean {
    return this.ext !== null;
  }

  /**
   * Starts timing what follows; false where it cannot: no extension, too many results outstanding, or a
   * query of this kind already running (a benchmark timing the whole frame: two cannot nest).
   */
  begin(): boolean {
    const { gl, ext } = this;
    if (!ext || this.active || this.inFlight.length >= this.maxInFlight) return false;
    if (gl.getQuery(ext.TIME_ELAPSED_EXT, gl.CURRENT_QUERY)) return false;
    const query = gl.createQuery();
    if (!query) return false;
    gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
    this.active = query;
    return true;
  }

  /** Ends the timing begun by `begin`; its result comes to `poll` with this tag. */
  end(tag: Tag): void {
    if (!this.ext || !this.active) return;
    this.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
    this.inFlight.push({ query: this.active, tag });
    this.active = null;
  }

  /** Hands over the results that came in, in milliseconds, oldest first. */
  poll(take: (ms: number, tag: Tag) => void): void {
    const { gl, ext } = this;
    if (!ext || !this.inFlight.length) return;
    const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT) as boolean;
    while (this.inFlight.length) {
      const { query, tag } = this.inFlight[0];
      if (!disjoint && !(gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE) as boolean)) break;
      this.inFlight.shift();
      if (!disjoint) take((gl.getQueryParameter(query, gl.QUERY_RESULT) as number) / 1e6, tag);
      gl.deleteQuery(query);
    }
  }

  /** Results still waited for (for tests). */
  get outstanding(): number {
    return this.inFlight.length;
  }

  /** Deletes the queries in flight (the renderer is disposed). */
  release(): void {
    if (this.active && this.ext) this.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
    for (const { query } of this.inFlight) this.gl.deleteQuery(query);
    if (this.active) this.gl.deleteQuery(this.active);
    this.inFlight.length = 0;
    this.active = null;
  }
}
