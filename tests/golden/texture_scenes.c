/* Texture scenes the oracle's scene player cannot express: cube textures (faces, edges, generated
 * coordinates), signed bump textures (V8U8, X8L8V8U8) with BUMPENVMAP / BUMPENVMAPLUMINANCE, the
 * ANISOTROPIC filter, TEMP and D3DTSS_CONSTANT, and textures changed or rewritten between draws and
 * frames. Renders each scene on a real IDirect3DDevice9 and writes the render target as a binary PPM
 * into the folder of argv[1] (a Windows path), one "<name> <HRESULT>" line per checked call and one
 * "dump <name>" line per image. Built and run by tests/golden/capture_texture_scenes.py; the same scenes
 * are drawn through d3d9emu by tests/test_texture_scenes.py (keep the two in step). */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;
static HWND window;
static const char *folder;
static int W, H;

static DWORD f2dw(float f) { DWORD d; memcpy(&d, &f, 4); return d; }

static void report(const char *name, HRESULT hr) {
  printf("%s %08lx\n", name, (unsigned long)hr);
  fflush(stdout);
}

static void open_device(int w, int h) {
  D3DPRESENT_PARAMETERS pp;
  memset(&pp, 0, sizeof(pp));
  W = w; H = h;
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = w;
  pp.BackBufferHeight = h;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.EnableAutoDepthStencil = TRUE;
  pp.AutoDepthStencilFormat = D3DFMT_D24S8;
  pp.hDeviceWindow = window;
  HRESULT hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
  report("create_device", hr);
  if (FAILED(hr)) exit(1);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_CULLMODE, D3DCULL_NONE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZENABLE, D3DZB_FALSE);
}

static void close_device(void) {
  IDirect3DDevice9_Release(dev);
  dev = NULL;
}

static void clear(DWORD colour) {
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, colour, 1.0f, 0);
  IDirect3DDevice9_BeginScene(dev);
}

/* Ends the scene and writes the render target as folder\name.ppm. */
static void dump(const char *name) {
  IDirect3DSurface9 *rt, *sys;
  D3DLOCKED_RECT lr;
  char path[MAX_PATH];
  int x, y;
  IDirect3DDevice9_EndScene(dev);
  IDirect3DDevice9_GetRenderTarget(dev, 0, &rt);
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, W, H, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &sys, NULL);
  IDirect3DDevice9_GetRenderTargetData(dev, rt, sys);
  IDirect3DSurface9_LockRect(sys, &lr, NULL, D3DLOCK_READONLY);
  snprintf(path, sizeof(path), "%s\\%s.ppm", folder, name);
  FILE *f = fopen(path, "wb");
  fprintf(f, "P6\n%d %d\n255\n", W, H);
  for (y = 0; y < H; y++)
    for (x = 0; x < W; x++) {
      DWORD c = ((DWORD *)((BYTE *)lr.pBits + lr.Pitch * y))[x];
      unsigned char px[3] = {(c >> 16) & 255, (c >> 8) & 255, c & 255};
      fwrite(px, 1, 3, f);
    }
  fclose(f);
  IDirect3DSurface9_UnlockRect(sys);
  IDirect3DSurface9_Release(sys);
  IDirect3DSurface9_Release(rt);
  printf("dump %s\n", name);
  fflush(stdout);
}

static void tss(DWORD stage, D3DTEXTURESTAGESTATETYPE type, DWORD value) {
  IDirect3DDevice9_SetTextureStageState(dev, stage, type, value);
}

static void ss(DWORD sampler, D3DSAMPLERSTATETYPE type, DWORD value) {
  IDirect3DDevice9_SetSamplerState(dev, sampler, type, value);
}

static void point(DWORD sampler) {
  ss(sampler, D3DSAMP_MINFILTER, D3DTEXF_POINT);
  ss(sampler, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
  ss(sampler, D3DSAMP_MIPFILTER, D3DTEXF_NONE);
}

/* Stage `stage` computes colour op(arg1, arg2) and alpha op(arg1, arg2). */
static void stage(DWORD s, DWORD cop, DWORD c1, DWORD c2, DWORD aop, DWORD a1, DWORD a2) {
  tss(s, D3DTSS_COLOROP, cop);
  tss(s, D3DTSS_COLORARG1, c1);
  tss(s, D3DTSS_COLORARG2, c2);
  tss(s, D3DTSS_ALPHAOP, aop);
  tss(s, D3DTSS_ALPHAARG1, a1);
  tss(s, D3DTSS_ALPHAARG2, a2);
}

/* Stages 0..7 back to the D3D9 defaults this program changes. */
static void reset_stages(void) {
  DWORD s;
  for (s = 0; s < 8; s++) {
    stage(s, s ? D3DTOP_DISABLE : D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_CURRENT,
          s ? D3DTOP_DISABLE : D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT);
    tss(s, D3DTSS_RESULTARG, D3DTA_CURRENT);
    tss(s, D3DTSS_CONSTANT, 0);
    tss(s, D3DTSS_TEXCOORDINDEX, s);
    tss(s, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    IDirect3DDevice9_SetTexture(dev, s, NULL);
  }
}

/* An XYZRHW quad over the pixels [x0, x1) x [y0, y1) (corners half a pixel up-left: pixel centres are
 * integers) with diffuse `diffuse` and `nt` texture-coordinate floats per corner in t (TL, TR, BL, BR):
 * nt 2 = one 2D set, 3 = one 3D set, 4 = two 2D sets. */
static void quad(float x0, float y0, float x1, float y1, DWORD diffuse, int nt, const float *t) {
  float v[4 * 9];
  int i, k, n = 5 + nt;
  DWORD fvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;
  if (nt == 2) fvf |= D3DFVF_TEX1;
  if (nt == 3) fvf |= D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0);
  if (nt == 4) fvf |= D3DFVF_TEX2;
  for (i = 0; i < 4; i++) {
    v[i * n] = (i & 1 ? x1 : x0) - 0.5f;
    v[i * n + 1] = (i & 2 ? y1 : y0) - 0.5f;
    v[i * n + 2] = 0.5f;
    v[i * n + 3] = 1.0f;
    memcpy(&v[i * n + 4], &diffuse, 4);
    for (k = 0; k < nt; k++) v[i * n + 5 + k] = t[i * nt + k];
  }
  IDirect3DDevice9_SetFVF(dev, fvf);
  IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, v, n * 4);
}

/* A quad whose coordinate sets both run 0..u1 x 0..v1. */
static void uv_quad(float x0, float y0, float x1, float y1, DWORD diffuse, float u1, float v1) {
  const float t[16] = {0, 0, 0, 0, u1, 0, u1, 0, 0, v1, 0, v1, u1, v1, u1, v1};
  quad(x0, y0, x1, y1, diffuse, 4, t);
}

static IDirect3DTexture9 *texture(UINT w, UINT h, UINT levels, D3DFORMAT fmt, const char *name) {
  IDirect3DTexture9 *t = NULL;
  report(name, IDirect3DDevice9_CreateTexture(dev, w, h, levels, 0, fmt, D3DPOOL_MANAGED, &t, NULL));
  return t;
}

/* Writes w x h 4-byte texels into level `level` of t, the rectangle r only (NULL: from the corner);
 * a rectangle's lock and unlock HRESULTs are reported. */
static void fill(IDirect3DTexture9 *t, UINT level, const RECT *r, UINT w, UINT h, const DWORD *texels) {
  D3DLOCKED_RECT lr;
  UINT x, y;
  HRESULT hr;
  if (!t) return;
  hr = IDirect3DTexture9_LockRect(t, level, &lr, r, 0);
  if (r) report("lock_rect", hr);
  if (FAILED(hr)) return;
  for (y = 0; y < h; y++)
    for (x = 0; x < w; x++) ((DWORD *)((BYTE *)lr.pBits + lr.Pitch * y))[x] = texels[y * w + x];
  hr = IDirect3DTexture9_UnlockRect(t, level);
  if (r) report("unlock_rect", hr);
}

static void fill16(IDirect3DTexture9 *t, UINT w, UINT h, const WORD *texels) {
  D3DLOCKED_RECT lr;
  UINT x, y;
  if (!t || FAILED(IDirect3DTexture9_LockRect(t, 0, &lr, NULL, 0))) return;
  for (y = 0; y < h; y++)
    for (x = 0; x < w; x++) ((WORD *)((BYTE *)lr.pBits + lr.Pitch * y))[x] = texels[y * w + x];
  IDirect3DTexture9_UnlockRect(t, 0);
}

/* ---- cube maps -------------------------------------------------------------------------------- */

/* Face f's texel (column i, row j): red names the face, green the column, blue the row. */
static DWORD cube_texel(int f, int i, int j) {
  return 0xff000000u | (DWORD)(20 + 40 * f) << 16 | (DWORD)(30 + 60 * i) << 8 | (DWORD)(30 + 60 * j);
}

/* The direction at face coordinates s, t in [-1, 1] of face f (D3D9's cube-map face conventions). */
static void face_direction(int f, float s, float t, float *d) {
  switch (f) {
  case 0: d[0] = 1; d[1] = -t; d[2] = -s; break;
  case 1: d[0] = -1; d[1] = -t; d[2] = s; break;
  case 2: d[0] = s; d[1] = 1; d[2] = t; break;
  case 3: d[0] = s; d[1] = -1; d[2] = -t; break;
  case 4: d[0] = s; d[1] = -t; d[2] = 1; break;
  default: d[0] = -s; d[1] = -t; d[2] = -1; break;
  }
}

/* Constant directions near face edges and corners (and one not of unit length), one cell each. */
static const float CUBE_DIRECTIONS[10][3] = {
  {1.0f, 0.96f, 0.92f}, {1.0f, -0.96f, -0.92f}, {-1.0f, 0.92f, 0.96f}, {0.96f, 1.0f, -0.92f},
  {-0.92f, -1.0f, 0.96f}, {0.92f, -0.96f, 1.0f}, {-0.96f, 0.92f, -1.0f}, {0.5f, 0.9f, 0.98f},
  {-0.3f, 0.99f, 0.97f}, {0.3f, -2.88f, -3.0f},
};

static IDirect3DCubeTexture9 *cube_texture(void) {
  IDirect3DCubeTexture9 *c = NULL;
  D3DLOCKED_RECT lr;
  int f, i, j;
  report("create_cube", IDirect3DDevice9_CreateCubeTexture(dev, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &c, NULL));
  for (f = 0; f < 6; f++) {
    IDirect3DCubeTexture9_LockRect(c, (D3DCUBEMAP_FACES)f, 0, &lr, NULL, 0);
    for (j = 0; j < 4; j++)
      for (i = 0; i < 4; i++) ((DWORD *)((BYTE *)lr.pBits + lr.Pitch * j))[i] = cube_texel(f, i, j);
    IDirect3DCubeTexture9_UnlockRect(c, (D3DCUBEMAP_FACES)f, 0);
  }
  return c;
}

static void cube_scenes(void) {
  IDirect3DCubeTexture9 *c;
  float t[12];
  int k, cell;
  open_device(32, 32);
  reset_stages();
  c = cube_texture();
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)c);
  point(0);
  stage(0, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT);
  clear(0xff000000);
  /* cells 0..5: the whole of face f over 8x8 pixels (2x2 pixels a texel); 6..15: CUBE_DIRECTIONS */
  for (cell = 0; cell < 16; cell++) {
    float x = (float)(8 * (cell % 4)), y = (float)(8 * (cell / 4));
    if (cell < 6) {
      for (k = 0; k < 4; k++) face_direction(cell, k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, &t[3 * k]);
    } else {
      for (k = 0; k < 4; k++) memcpy(&t[3 * k], CUBE_DIRECTIONS[cell - 6], 12);
    }
    quad(x, y, x + 8, y + 8, 0xffffffff, 3, t);
  }
  dump("cube_faces");
  IDirect3DCubeTexture9_Release(c);
  close_device();
}

static void set_matrix(D3DTRANSFORMSTATETYPE which, const float *m) {
  IDirect3DDevice9_SetTransform(dev, which, (const D3DMATRIX *)m);
}

/* A D3DX sphere (radius 1, 16 slices, 16 stacks) at the origin seen from (0, 0, -3), 45 degrees. */
static void sphere_view(void) {
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 3, 1};
  float cot = 1.0f / tanf(3.14159265f / 8.0f), zn = 1.0f, zf = 10.0f;
  float proj[16] = {cot, 0, 0, 0, 0, cot, 0, 0, 0, 0, zf / (zf - zn), 1, 0, 0, -zn * zf / (zf - zn), 0};
  set_matrix(D3DTS_WORLD, identity);
  set_matrix(D3DTS_VIEW, view);
  set_matrix(D3DTS_PROJECTION, proj);
}

static void cube_texgen_scenes(void) {
  IDirect3DCubeTexture9 *c;
  ID3DXMesh *mesh = NULL;
  const float rotation[16] = {0.8f, 0.0f, -0.6f, 0, 0, 1, 0, 0, 0.6f, 0.0f, 0.8f, 0, 0, 0, 0, 1};
  open_device(64, 64);
  reset_stages();
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZENABLE, D3DZB_TRUE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_CULLMODE, D3DCULL_CCW);
  c = cube_texture();
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)c);
  point(0);
  stage(0, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT);
  sphere_view();
  report("create_sphere", D3DXCreateSphere(dev, 1.0f, 16, 16, &mesh, NULL));
  tss(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACENORMAL);
  clear(0xff000000);
  mesh->lpVtbl->DrawSubset(mesh, 0);
  dump("cube_normal_sphere");
  tss(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR);
  clear(0xff000000);
  mesh->lpVtbl->DrawSubset(mesh, 0);
  dump("cube_reflection_sphere");
  /* a world rotation about y: normals turn with it */
  set_matrix(D3DTS_WORLD, rotation);
  tss(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACENORMAL);
  clear(0xff000000);
  mesh->lpVtbl->DrawSubset(mesh, 0);
  dump("cube_normal_sphere_rotated");
  mesh->lpVtbl->Release(mesh);
  IDirect3DCubeTexture9_Release(c);
  close_device();
}

/* ---- bump mapping ----------------------------------------------------------------------------- */

/* The 4x4 bump texels, (du, dv) as signed bytes, row by row. */
static const signed char BUMP_DUDV[16][2] = {
  {0, 0}, {127, 0}, {0, 127}, {-127, 0}, {0, -127}, {64, 64}, {-64, 64}, {127, -127},
  {-128, 0}, {0, -128}, {64, -127}, {-127, -64}, {127, 127}, {-64, -64}, {32, -32}, {-128, -128},
};
static const BYTE BUMP_L[16] = {0, 32, 64, 96, 128, 160, 192, 255, 255, 192, 160, 128, 96, 64, 32, 0};

/* The 8x8 texture the bump perturbs the coordinates of: red the column, green the row. */
static DWORD bumped_texel(int i, int j) {
  return 0xff000080u | (DWORD)(16 + 32 * i) << 16 | (DWORD)(16 + 32 * j) << 8;
}

static void bump_matrix(float m00, float m01, float m10, float m11) {
  tss(0, D3DTSS_BUMPENVMAT00, f2dw(m00));
  tss(0, D3DTSS_BUMPENVMAT01, f2dw(m01));
  tss(0, D3DTSS_BUMPENVMAT10, f2dw(m10));
  tss(0, D3DTSS_BUMPENVMAT11, f2dw(m11));
}

static void bump_scenes(void) {
  IDirect3DTexture9 *v8u8, *x8l8v8u8, *target, *lum, *colour;
  WORD dudv[16];
  DWORD ldudv[16], texels[64];
  int k;
  open_device(32, 32);
  reset_stages();
  for (k = 0; k < 16; k++) {
    dudv[k] = (WORD)((BYTE)BUMP_DUDV[k][0] | (BYTE)BUMP_DUDV[k][1] << 8);
    ldudv[k] = (DWORD)dudv[k] | (DWORD)BUMP_L[k] << 16;
  }
  for (k = 0; k < 64; k++) texels[k] = bumped_texel(k % 8, k / 8);
  v8u8 = texture(4, 4, 1, D3DFMT_V8U8, "create_v8u8");
  fill16(v8u8, 4, 4, dudv);
  x8l8v8u8 = texture(4, 4, 1, D3DFMT_X8L8V8U8, "create_x8l8v8u8");
  fill(x8l8v8u8, 0, NULL, 4, 4, ldudv);
  target = texture(8, 8, 1, D3DFMT_A8R8G8B8, "create_bumped");
  fill(target, 0, NULL, 8, 8, texels);
  point(0);
  point(1);
  IDirect3DDevice9_SetTexture(dev, 1, (IDirect3DBaseTexture9 *)target);
  stage(1, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT);

  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)v8u8);
  tss(0, D3DTSS_COLOROP, D3DTOP_BUMPENVMAP);
  bump_matrix(0.25f, -0.125f, 0.125f, 0.25f);
  clear(0xff000000);
  uv_quad(0, 0, 32, 32, 0xffffffff, 1, 1);
  dump("bumpenvmap");
  bump_matrix(-0.5f, 0.25f, 0.25f, 0.5f);
  clear(0xff000000);
  uv_quad(0, 0, 32, 32, 0xffffffff, 1, 1);
  dump("bumpenvmap_mat2");
  tss(0, D3DTSS_COLOROP, D3DTOP_BUMPENVMAPLUMINANCE);
  bump_matrix(0.25f, -0.125f, 0.125f, 0.25f);
  tss(0, D3DTSS_BUMPENVLSCALE, f2dw(0.5f));
  tss(0, D3DTSS_BUMPENVLOFFSET, f2dw(0.25f));
  clear(0xff000000);
  uv_quad(0, 0, 32, 32, 0xffffffff, 1, 1);
  dump("bumpenvmapluminance_v8u8");
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)x8l8v8u8);
  clear(0xff000000);
  uv_quad(0, 0, 32, 32, 0xffffffff, 1, 1);
  dump("bumpenvmapluminance_x8l8v8u8");

  /* visual.c fixed_function_bumpmap_test's luminance part (L 0.25, no offset, a 0x00ff80c0 texel), with
   * an X8L8V8U8 texel 0x00004000 for its L6V5U5 one */
  lum = texture(1, 1, 1, D3DFMT_X8L8V8U8, "create_x8l8v8u8_1x1");
  ldudv[0] = 0x00400000;
  fill(lum, 0, NULL, 1, 1, ldudv);
  colour = texture(1, 1, 1, D3DFMT_X8R8G8B8, "create_x8r8g8b8_1x1");
  texels[0] = 0x00ff80c0;
  fill(colour, 0, NULL, 1, 1, texels);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)lum);
  IDirect3DDevice9_SetTexture(dev, 1, (IDirect3DBaseTexture9 *)colour);
  bump_matrix(0.0f, 0.5f, -0.5f, 0.0f);
  {
    const float scales[3][2] = {{2.0f, 0.1f}, {10.0f, 10.0f}, {1000.0f, -1.0f}};
    const char *names[3] = {"luminance_scale2_offset0.1", "luminance_scale10_offset10", "luminance_scale1000_offset-1"};
    for (k = 0; k < 3; k++) {
      tss(0, D3DTSS_BUMPENVLSCALE, f2dw(scales[k][0]));
      tss(0, D3DTSS_BUMPENVLOFFSET, f2dw(scales[k][1]));
      clear(0xff000000);
      uv_quad(0, 0, 32, 32, 0xffffffff, 1, 1);
      dump(names[k]);
    }
  }
  if (v8u8) IDirect3DTexture9_Release(v8u8);
  if (x8l8v8u8) IDirect3DTexture9_Release(x8l8v8u8);
  if (lum) IDirect3DTexture9_Release(lum);
  IDirect3DTexture9_Release(colour);
  IDirect3DTexture9_Release(target);
  close_device();
}

/* ---- anisotropic filtering -------------------------------------------------------------------- */

/* Level 0 of the 64x64 floor texture: 4x4-texel squares, white / dark grey, a red stripe every 16 rows. */
static DWORD floor_texel(int i, int j) {
  if (j % 16 == 0) return 0xffff2020;
  return ((i / 4 + j / 4) % 2) ? 0xffffffff : 0xff202020;
}

static void aniso_scenes(void) {
  IDirect3DTexture9 *t;
  static DWORD levels[7][64 * 64];
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float zn = 0.5f, zf = 30.0f;
  float proj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, zf / (zf - zn), 1, 0, 0, -zn * zf / (zf - zn), 0};
  /* the floor y = -1, x -2..2, z 1..20, texture repeated 4 times across and 16 times along */
  const float floor_quad[4][5] = {
    {-2, -1, 20, 0, 16}, {2, -1, 20, 4, 16}, {-2, -1, 1, 0, 0}, {2, -1, 1, 4, 0},
  };
  const DWORD max_aniso[3] = {1, 4, 16};
  const char *names[3] = {"anisotropic1", "anisotropic4", "anisotropic16"};
  int size, level, i, j, k, c;
  open_device(64, 64);
  reset_stages();
  for (j = 0; j < 64; j++)
    for (i = 0; i < 64; i++) levels[0][j * 64 + i] = floor_texel(i, j);
  /* each smaller level the rounded mean of 2x2 texels of the one above */
  for (level = 1, size = 32; level < 7; level++, size /= 2)
    for (j = 0; j < size; j++)
      for (i = 0; i < size; i++) {
        DWORD out = 0;
        for (c = 0; c < 32; c += 8) {
          const DWORD *up = levels[level - 1];
          int n = 2 * size, sum = 0;
          sum += (up[(2 * j) * n + 2 * i] >> c) & 255;
          sum += (up[(2 * j) * n + 2 * i + 1] >> c) & 255;
          sum += (up[(2 * j + 1) * n + 2 * i] >> c) & 255;
          sum += (up[(2 * j + 1) * n + 2 * i + 1] >> c) & 255;
          out |= (DWORD)((sum + 2) / 4) << c;
        }
        levels[level][j * size + i] = out;
      }
  t = texture(64, 64, 7, D3DFMT_A8R8G8B8, "create_floor");
  for (level = 0; level < 7; level++) fill(t, level, NULL, 64 >> level, 64 >> level, levels[level]);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)t);
  stage(0, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT);
  set_matrix(D3DTS_WORLD, identity);
  set_matrix(D3DTS_VIEW, identity);
  set_matrix(D3DTS_PROJECTION, proj);
  ss(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
  ss(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR);
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_TEX1);
  for (k = -1; k < 3; k++) {
    ss(0, D3DSAMP_MINFILTER, k < 0 ? D3DTEXF_LINEAR : D3DTEXF_ANISOTROPIC);
    ss(0, D3DSAMP_MAXANISOTROPY, k < 0 ? 1 : max_aniso[k]);
    clear(0xff0000ff);
    IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, floor_quad, sizeof(floor_quad[0]));
    dump(k < 0 ? "linear" : names[k]);
  }
  IDirect3DTexture9_Release(t);
  close_device();
}

/* ---- TEMP, CONSTANT and a texture changed between draws -------------------------------------- */

static void stage_scenes(void) {
  IDirect3DTexture9 *a, *b;
  const DWORD texels_a[4] = {0xffff0000, 0xff00ff00, 0xff0000ff, 0xffffffff};
  const DWORD texels_b[4] = {0xff804020, 0xff208040, 0xff402080, 0xff000000};
  const DWORD diffuse = 0xff408020;
  DWORD s;
  open_device(32, 32);
  reset_stages();
  IDirect3DDevice9_SetRenderState(dev, D3DRS_TEXTUREFACTOR, 0xff204080);
  clear(0xff000000);
  /* top left: ADD(DIFFUSE, TEMP), TEMP never written reads 0 */
  stage(0, D3DTOP_ADD, D3DTA_DIFFUSE, D3DTA_TEMP, D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_CURRENT);
  uv_quad(0, 0, 16, 16, diffuse, 1, 1);
  /* top right: SELECTARG1 TEMP */
  stage(0, D3DTOP_SELECTARG1, D3DTA_TEMP, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_CURRENT);
  uv_quad(16, 0, 32, 16, diffuse, 1, 1);
  /* bottom left: TEMP's alpha, shown as the colour by stage 1 */
  stage(0, D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_TEMP, D3DTA_CURRENT);
  stage(1, D3DTOP_SELECTARG1, D3DTA_CURRENT | D3DTA_ALPHAREPLICATE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_CURRENT, D3DTA_CURRENT);
  uv_quad(0, 16, 16, 32, diffuse, 1, 1);
  /* bottom right: stage 0 writes TFACTOR to TEMP (CURRENT stays the diffuse), stage 1 adds the two */
  stage(0, D3DTOP_SELECTARG1, D3DTA_TFACTOR, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_CURRENT);
  tss(0, D3DTSS_RESULTARG, D3DTA_TEMP);
  stage(1, D3DTOP_ADD, D3DTA_CURRENT, D3DTA_TEMP, D3DTOP_SELECTARG1, D3DTA_CURRENT, D3DTA_CURRENT);
  uv_quad(16, 16, 32, 32, diffuse, 1, 1);
  dump("temp");

  reset_stages();
  clear(0xff000000);
  tss(0, D3DTSS_CONSTANT, 0x80102030);
  tss(1, D3DTSS_CONSTANT, 0x40302010);
  tss(2, D3DTSS_CONSTANT, 0x808080ff);
  stage(0, D3DTOP_SELECTARG1, D3DTA_CONSTANT, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_CONSTANT, D3DTA_CURRENT);
  stage(1, D3DTOP_ADD, D3DTA_CURRENT, D3DTA_CONSTANT, D3DTOP_ADD, D3DTA_CURRENT, D3DTA_CONSTANT);
  stage(2, D3DTOP_MODULATE, D3DTA_CURRENT, D3DTA_CONSTANT, D3DTOP_MODULATE, D3DTA_CURRENT, D3DTA_CONSTANT);
  uv_quad(0, 0, 16, 32, diffuse, 1, 1);
  /* right half: the same cascade's alpha, shown by stage 3 */
  stage(3, D3DTOP_SELECTARG1, D3DTA_CURRENT | D3DTA_ALPHAREPLICATE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_CURRENT, D3DTA_CURRENT);
  uv_quad(16, 0, 32, 32, diffuse, 1, 1);
  dump("constant_per_stage");

  reset_stages();
  a = texture(2, 2, 1, D3DFMT_A8R8G8B8, "create_a");
  fill(a, 0, NULL, 2, 2, texels_a);
  b = texture(2, 2, 1, D3DFMT_A8R8G8B8, "create_b");
  fill(b, 0, NULL, 2, 2, texels_b);
  point(0);
  stage(0, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT);
  clear(0xff000000);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)a);
  uv_quad(0, 0, 16, 32, diffuse, 1, 1);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)b);
  uv_quad(16, 0, 32, 32, diffuse, 1, 1);
  /* and back to a in the middle band */
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)a);
  uv_quad(8, 12, 24, 20, diffuse, 1, 1);
  dump("texture_switch_in_frame");
  for (s = 0; s < 8; s++) IDirect3DDevice9_SetTexture(dev, s, NULL);
  IDirect3DTexture9_Release(a);
  IDirect3DTexture9_Release(b);
  close_device();
}

/* ---- a texture rewritten between frames and between draws ------------------------------------ */

static void solid_texels(DWORD *out, int n, DWORD base, DWORD step) {
  int k;
  for (k = 0; k < n; k++) out[k] = 0xff000000u | ((base + step * (DWORD)k) & 0x00ffffffu);
}

/* The 8x8 level 0 over 16x16 pixels (magnified: level 0) and the 4x4 level 1 twice over 8x8 pixels
 * (LOD 1: level 1), at (x, y). */
static void level_quads(float x, float y) {
  uv_quad(x, y, x + 16, y + 16, 0xffffffff, 1, 1);
  uv_quad(x + 16, y, x + 24, y + 8, 0xffffffff, 2, 2);
}

static void dirty_scenes(void) {
  IDirect3DTexture9 *t;
  DWORD level0[64], level1[16], level0b[64], level0c[64], patch[4];
  const RECT rect = {1, 1, 3, 3};
  open_device(32, 32);
  reset_stages();
  solid_texels(level0, 64, 0x200000, 0x030201);
  solid_texels(level1, 16, 0x00c000, 0x0a000a);
  solid_texels(level0b, 64, 0x002000, 0x010302);
  solid_texels(level0c, 64, 0x000020, 0x020103);
  solid_texels(patch, 4, 0xffff00, 0x000040);
  t = texture(8, 8, 2, D3DFMT_A8R8G8B8, "create_dirty");
  fill(t, 0, NULL, 8, 8, level0);
  fill(t, 1, NULL, 4, 4, level1);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)t);
  ss(0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
  ss(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
  ss(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
  stage(0, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT, D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_CURRENT);
  clear(0xff000000);
  level_quads(0, 0);
  dump("frame1");
  /* between frames: level 0 rewritten, level 1 untouched */
  fill(t, 0, NULL, 8, 8, level0b);
  clear(0xff000000);
  level_quads(0, 0);
  dump("frame2_level0_rewritten");
  /* between frames: a 2x2 rectangle of level 1 */
  fill(t, 1, &rect, 2, 2, patch);
  clear(0xff000000);
  level_quads(0, 0);
  dump("frame3_level1_rect");
  /* in one frame: draw, rewrite level 0, draw again below */
  clear(0xff000000);
  level_quads(0, 0);
  fill(t, 0, NULL, 8, 8, level0c);
  level_quads(0, 16);
  dump("rewritten_between_draws");
  IDirect3DDevice9_SetTexture(dev, 0, NULL);
  IDirect3DTexture9_Release(t);
  close_device();
}

int main(int argc, char **argv) {
  WNDCLASSA wc;
  if (argc < 2) {
    fprintf(stderr, "usage: texture_scenes FOLDER\n");
    return 2;
  }
  folder = argv[1];
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "texture_scenes";
  RegisterClassA(&wc);
  window = CreateWindowA("texture_scenes", "texture_scenes", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  cube_scenes();
  cube_texgen_scenes();
  bump_scenes();
  aniso_scenes();
  stage_scenes();
  dirty_scenes();
  IDirect3D9_Release(d3d);
  DestroyWindow(window);
  return 0;
}
