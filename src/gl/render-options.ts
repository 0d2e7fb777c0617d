/** The renderer's settings; kept apart from the renderer so Node code can use them without shaders. */
export type ShadingMethod = 'flat' | 'gouraud' | 'phong';
export type ReflectionModel = 'phong' | 'blinn';
export type TermView = 'full' | 'ambient' | 'diffuse' | 'specular' | 'light';

export interface RenderOptions {
  shading: ShadingMethod;
  reflectionModel: ReflectionModel;
  /** which part of the equation is shown */
  terms: TermView;
  /** with terms = 'light': the index of the light whose contribution is shown */
  soloLight: number;
  /** stripe pixels where a channel of I exceeds 1 */
  overexposure: boolean;
  /** back faces lit with the flipped normal, or culled */
  backFaces: 'flip' | 'cull';
  /** 'naive' = plain pow(dot(R, V), n), kept to show its error */
  specularPower: 'stable' | 'naive';
  hedgehog: boolean;
  gizmos: boolean;
  /** 'auto': the specialised variant once it is ready, the generic one meanwhile */
  program: 'auto' | 'specialised' | 'generic';
  /**
   * per-fragment Phong shaded in one pass, or deferred (a G-buffer pass, then the lighting once per
   * pixel: the same pixels, cheaper with several lights, deferred.ts); 'auto' picks deferred from
   * deferredMinLights lights on where float targets are available
   */
  lightingPass: 'auto' | 'forward' | 'deferred';
  /** the lecture's pitfall switch: normals × (M^T)^-1 (right) or × M (wrong) */
  normalMatrix: 'inverseTranspose' | 'model';
  /** left half with normals × M, right half with (M^T)^-1, for comparison */
  splitNormals: boolean;
  /** left half as chosen, right half with Gouraud shading or the Blinn-Phong highlight, for comparison */
  compare: 'none' | 'gouraud' | 'blinn';
  /** re-normalise normals after the transformation and the interpolation (switch off to see why it is needed) */
  renormalize: boolean;
  /** vertical field of view, radians */
  fovY: number;
  background: [number, number, number];
}

export const defaultRenderOptions: Readonly<RenderOptions> = {
  shading: 'phong',
  reflectionModel: 'phong',
  terms: 'full',
  soloLight: 0,
  overexposure: false,
  backFaces: 'flip',
  specularPower: 'stable',
  hedgehog: false,
  gizmos: true,
  program: 'auto',
  lightingPass: 'auto',
  normalMatrix: 'inverseTranspose',
  splitNormals: false,
  compare: 'none',
  renormalize: true,
  fovY: (45 * Math.PI) / 180,
  background: [0.12, 0.13, 0.16],
};

