// The lecture's lighting equation in camera coordinates, term for term as
// src/math/lighting.ts. Included by the vertex shader (flat, Gouraud) and the
// fragment shader (per-fragment Phong).
//
// Specialised programs get constants through #define: NUM_LIGHTS, HAS_AMBIENT,
// HAS_DIFFUSE, HAS_SPECULAR (0 or 1) and USE_BLINN, USE_GATED,
// USE_REFLECT_GLSL, USE_NAIVE_POW (true or false). The
// generic program (GENERIC) reads the same switches from uniforms, so one
// program covers every scene while a specialised one compiles.

#ifdef GENERIC
  #define MAX_LIGHTS 16
  uniform int u_lightCount;
  uniform vec3 u_terms;          // ambient, diffuse, specular: 1.0 on, 0.0 off
  uniform ivec4 u_modes;         // blinn, gated, reflectGlsl, naivePow
  #define LIGHT_COUNT u_lightCount
  #define USE_BLINN (u_modes.x != 0)
  #define USE_GATED (u_modes.y != 0)
  #define USE_REFLECT_GLSL (u_modes.z != 0)
  #define USE_NAIVE_POW (u_modes.w != 0)
  #define HAS_AMBIENT 1
  #define HAS_DIFFUSE 1
  #define HAS_SPECULAR 1
  #define TERM_AMBIENT u_terms.x
  #define TERM_DIFFUSE u_terms.y
  #define TERM_SPECULAR u_terms.z
#else
  #define MAX_LIGHTS NUM_LIGHTS
  #define LIGHT_COUNT NUM_LIGHTS
  #define TERM_AMBIENT 1.0
  #define TERM_DIFFUSE 1.0
  #define TERM_SPECULAR 1.0
#endif

#if HAS_AMBIENT
uniform vec3 u_Ia;
uniform vec3 u_ka;
#endif

#if MAX_LIGHTS > 0
// Positions are camera coordinates taken relative to a point near the mesh
// (the renderer's Frame.origin), so that float32 keeps them small: the eye
// is then at u_eye instead of the origin. The axes, and so N, L, V and R, are
// the camera's.
uniform vec3 u_eye;
uniform vec3 u_lightPosition[MAX_LIGHTS];   // camera coordinates, relative like P
uniform vec3 u_attenuation[MAX_LIGHTS];     // c1, c2, c3
#if HAS_DIFFUSE
uniform vec3 u_kd;
uniform vec3 u_Id[MAX_LIGHTS];
#endif
#if HAS_SPECULAR
uniform vec3 u_ks;
uniform float u_n;
uniform vec3 u_Is[MAX_LIGHTS];
#endif
#endif

// f_att = min(1, 1/(c1 + c2·d + c3·d²)); a zero denominator means no attenuation
float attenuation(vec3 c, float d) {
  float denominator = c.x + c.y * d + c.z * d * d;
  return denominator > 0.0 ? min(1.0, 1.0 / denominator) : 1.0;
}

// (1 − s)^n for s = 1 − cos α in [0, 2], without pow's loss of precision:
// for unit a and b, 1 − a·b = |a − b|²/2 keeps full precision where a·b
// rounds to 1, and for small s, log(1 − s) = −2·atanh(u) with
// u = s/(2 − s) comes from a short series (u < 1/15, remainder < 1e-11).
// n = 0 gives 1 (0^0 = 1); s ≥ 1 (cos α ≤ 0) gives 0; s < 0 (cos α > 1, only
// for an un-normalised normal) gives the power above 1. Written with selects
// instead of branches: GPUs and SwiftShader run both sides anyway.
float powOneMinus(float s, float n) {
  float u = s / (2.0 - s);
  float u2 = u * u;
  float series = -2.0 * u * (1.0 + u2 * (1.0 / 3.0 + u2 * (1.0 / 5.0 + u2 * (1.0 / 7.0))));
  float logc = abs(s) < 0.125 ? series : log(max(1.0 - s, 1e-30));
  float r = s >= 1.0 ? 0.0 : exp(n * logc);
  return n == 0.0 ? 1.0 : r;
}

// max(0, a·b)^n for unit b, and unit a where unitA (else a as it is); the
// naive form is kept to show the difference
float specularPower(vec3 a, vec3 b, float n, bool unitA) {
  if (USE_NAIVE_POW) {
    if (n == 0.0) return 1.0;   // GLSL leaves pow(0, 0) undefined
    // pow(0, n) is exp2(n·log2(0)), and SwiftShader's log2(0) is −127, not −∞:
    // a highlight of 2^(−127n) where a·b ≤ 0 (84/255 at n = 0.01), so 0 explicitly
    float c = dot(a, b);
    return c > 0.0 ? pow(c, n) : 0.0;
  }
  vec3 diff = a - b;
  float s = 0.5 * dot(diff, diff);
  // 1 − a·b = |a − b|²/2 only for unit a: an un-normalised a adds (1 − |a|²)/2
  if (!unitA) s += 0.5 * (1.0 - dot(a, a));
  return powOneMinus(s, n);
}

// 1 − R·V for unit L and V and R the reflection of L about N's direction, from parts that
// are small at the highlight's peak: with S = L + V and D = L − V, R − V = (N̂·D)·N̂ − S⊥
// (S⊥ is S without its part along N̂), so 1 − R·V = |R − V|²/2 = ((N̂·D)² + |S⊥|²)/2.
// Neither R nor R − V is rounded on the way: near R = V their rounding was the largest
// error at high n, and the error of S⊥ along N̂ only enters squared (docs/accuracy.md).
// A sum of squares: never below 0.
float oneMinusRdotV(vec3 N, vec3 L, vec3 V, float NN) {
  vec3 S = L + V;
  float ND = dot(N, L - V);
  vec3 perp = S - (dot(N, S) / NN) * N;
  return 0.5 * (ND * ND / NN + dot(perp, perp));
}

// I at point P (relative camera coordinates) with normal N: unit where unitN, else used as it
// is (the pitfall of not normalising after the transformation)
vec3 lighting(vec3 P, vec3 N, bool unitN) {
  vec3 I = vec3(0.0);
#if HAS_AMBIENT
  I += TERM_AMBIENT * u_Ia * u_ka;
#endif
#if MAX_LIGHTS > 0 && (HAS_DIFFUSE || HAS_SPECULAR)
  // a zero normal (degenerate-normal) has no direction: no diffuse, no specular
  if (dot(N, N) == 0.0) return I;
  vec3 toEye = u_eye - P;      // −P in camera coordinates, whose origin is the eye
  vec3 V = normalize(toEye);
  float eyeOff = dot(toEye, toEye) > 0.0 ? 1.0 : 0.0;   // 0 when the eye sits at the point
  // a constant trip count in specialised programs, so the loop unrolls
  for (int i = 0; i < MAX_LIGHTS; ++i) {
  #ifdef GENERIC
    if (i >= LIGHT_COUNT) break;
  #endif
    vec3 toLight = u_lightPosition[i] - P;
    float d = length(toLight);
    // a light at the point has no direction and contributes nothing
    float lit = d > 0.0 ? 1.0 : 0.0;
    vec3 L = toLight * (lit / max(d, 1e-38));
    float NdotL = dot(N, L);
    float fatt = attenuation(u_attenuation[i], d);
    vec3 term = vec3(0.0);
  #if HAS_DIFFUSE
    term += TERM_DIFFUSE * u_Id[i] * u_kd * max(0.0, NdotL);
  #endif
  #if HAS_SPECULAR
    float factor;
    if (USE_BLINN) {
      vec3 H = normalize(L + V);
      factor = specularPower(N, H, u_n, unitN);
    } else {
      // float32's normalize leaves |N| = 1 ± 2·10⁻⁷, and 2N(N·L) − L then turns R by up to
      // 4·10⁻⁷ rad off the reflection: for a unit N, the reflection about N's direction
      // (divided by N·N); un-normalised, N as it is (the pitfall shows its own R)
      float NN = unitN ? dot(N, N) : 1.0;
      vec3 R = USE_REFLECT_GLSL ? reflect(-L, N) + (2.0 * NdotL * (1.0 - NN) / NN) * N : 2.0 * N * (NdotL / NN) - L;
      factor = (USE_NAIVE_POW || !unitN) ? specularPower(R, V, u_n, unitN) : powOneMinus(oneMinusRdotV(N, L, V, NN), u_n);
    }
    // gated mode: no highlight where the light is behind the surface
    float gate = (USE_GATED && NdotL <= 0.0) ? 0.0 : 1.0;
    term += (TERM_SPECULAR * gate * eyeOff * factor) * u_Is[i] * u_ks;
  #endif
    I += (lit * fatt) * term;
  }
#endif
  return I;
}
