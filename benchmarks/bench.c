/* The project's native peer benchmark: the shared oracle's bench.c extended with textured scenes.
 * Timing on a real Direct3D 9 (Wine's wined3d): ms per frame for
 *  tut04          - the Tut04_Lights cylinder (100-vertex strip, 1 directional light) at WxH
 *  draws          - N small D3DX boxes per frame, each with its own world matrix and material, 3 lights
 *  tut05          - the Tut05_Textures cylinder (50 segments, XYZ|DIFFUSE|TEX1 in a vertex buffer, lighting
 *                   off), a 256x256 A8R8G8B8 texture made in code, MODULATE TEXTURE x DIFFUSE, LINEAR filters
 *  textured_draws - N lit boxes of one XYZ|NORMAL|TEX1 vertex buffer per frame (SetMaterial + SetTransform
 *                   per draw as in draws), SetTexture among 4 64x64 textures every INTERVAL draws
 *                   (INTERVAL 0: one texture bound once per frame)
 *  box_draws      - textured_draws with no texture bound (the same vertex buffer and draws)
 * Each frame ends with a read-back of the render target (what a headless test does). Prints the mean
 * (ms_per_frame, as the oracle's bench.c does), the median and the fastest of the frames (median_ms_per_frame,
 * min_ms_per_frame).
 * Arguments: scene W H frames draws readback interval [dump.bmp: the last frame, to compare pictures]. */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

struct V { float x, y, z, nx, ny, nz; };
struct TV { float x, y, z; DWORD color; float tu, tv; };           /* Tut05's CUSTOMVERTEX */
struct BV { float x, y, z, nx, ny, nz, tu, tv; };                  /* textured box vertex */

static int by_value(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return (x > y) - (x < y); }

static double now(void) { LARGE_INTEGER f, c; QueryPerformanceFrequency(&f); QueryPerformanceCounter(&c); return (double)c.QuadPart / f.QuadPart; }

/* Texel (x, y) of pattern k, as A8R8G8B8: the emulator's bench.py makes the same texels. */
static DWORD texel(int k, int x, int y) {
  DWORD r = (x * 255 / 63 + 64 * k) & 0xff, g = (y * 255 / 63) & 0xff, b = ((x ^ y) * 4 + 32 * k) & 0xff;
  return 0xff000000u | (r << 16) | (g << 8) | b;
}

static IDirect3DTexture9 *make_texture(IDirect3DDevice9 *dev, int size, int k) {
  IDirect3DTexture9 *t; D3DLOCKED_RECT lr; int x, y;
  if (FAILED(IDirect3DDevice9_CreateTexture(dev, size, size, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, NULL))) exit(2);
  IDirect3DTexture9_LockRect(t, 0, &lr, NULL, 0);
  for (y = 0; y < size; y++) for (x = 0; x < size; x++) ((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x] = texel(k, x * 64 / size, y * 64 / size);
  IDirect3DTexture9_UnlockRect(t, 0);
  return t;
}

int main(int argc, char **argv) {
  const char *scene = argc > 1 ? argv[1] : "tut04";
  int W = argc > 2 ? atoi(argv[2]) : 640, H = argc > 3 ? atoi(argv[3]) : 480, frames = argc > 4 ? atoi(argv[4]) : 50;
  int ndraws = argc > 5 ? atoi(argv[5]) : 1000, readback = argc > 6 ? atoi(argv[6]) : 1;
  int interval = argc > 7 ? atoi(argv[7]) : 10;
  int tut05 = !strcmp(scene, "tut05"), textured = !strcmp(scene, "textured_draws"), boxes = textured || !strcmp(scene, "box_draws");
  WNDCLASSA wc = {0}; wc.lpfnWndProc = DefWindowProcA; wc.lpszClassName = "b"; RegisterClassA(&wc);
  HWND w = CreateWindowA("b", "b", WS_OVERLAPPEDWINDOW, 0, 0, W, H, 0, 0, 0, 0);
  IDirect3D9 *d = Direct3DCreate9(D3D_SDK_VERSION); IDirect3DDevice9 *dev;
  D3DPRESENT_PARAMETERS pp = {0}; pp.Windowed = TRUE; pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = W; pp.BackBufferHeight = H; pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.EnableAutoDepthStencil = TRUE; pp.AutoDepthStencilFormat = D3DFMT_D24S8; pp.hDeviceWindow = w;
  if (FAILED(IDirect3D9_CreateDevice(d, 0, D3DDEVTYPE_HAL, w, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev))) return 1;
  IDirect3DSurface9 *rt, *sys; IDirect3DDevice9_GetRenderTarget(dev, 0, &rt);
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, W, H, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &sys, 0);
  struct V cyl[100]; int i, f;
  for (i = 0; i < 50; i++) { float t = 2 * 3.14159265f * i / 49; struct V a = { sinf(t), -1, cosf(t), sinf(t), 0, cosf(t) }, b = a; b.y = 1; cyl[2*i] = a; cyl[2*i+1] = b; }
  ID3DXMesh *box; D3DXCreateBox(dev, 0.1f, 0.1f, 0.1f, &box, NULL);
  /* Tut05: the cylinder in a vertex buffer, as the SDK's InitGeometry makes it. */
  IDirect3DVertexBuffer9 *tvb; struct TV *tv;
  IDirect3DDevice9_CreateVertexBuffer(dev, 100 * sizeof(struct TV), 0, D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1, D3DPOOL_DEFAULT, &tvb, NULL);
  IDirect3DVertexBuffer9_Lock(tvb, 0, 0, (void **)&tv, 0);
  for (i = 0; i < 50; i++) {
    float t = 2 * 3.14159265f * i / 49;
    struct TV a = { sinf(t), -1, cosf(t), 0xffffffff, i / 49.0f, 1 }, b = a; b.y = 1; b.tv = 0;
    tv[2*i] = a; tv[2*i+1] = b;
  }
  IDirect3DVertexBuffer9_Unlock(tvb);
  /* The textured box: 6 faces of 4 vertices, 0.1 on a side, indexed. */
  IDirect3DVertexBuffer9 *bvb; IDirect3DIndexBuffer9 *bib; struct BV *bv; WORD *bi;
  IDirect3DDevice9_CreateVertexBuffer(dev, 24 * sizeof(struct BV), D3DUSAGE_WRITEONLY, D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1, D3DPOOL_MANAGED, &bvb, NULL);
  IDirect3DDevice9_CreateIndexBuffer(dev, 36 * sizeof(WORD), D3DUSAGE_WRITEONLY, D3DFMT_INDEX16, D3DPOOL_MANAGED, &bib, NULL);
  IDirect3DVertexBuffer9_Lock(bvb, 0, 0, (void **)&bv, 0); IDirect3DIndexBuffer9_Lock(bib, 0, 0, (void **)&bi, 0);
  for (i = 0; i < 6; i++) {
    int axis = i / 2, c; float s = i % 2 ? 1.0f : -1.0f;
    for (c = 0; c < 4; c++) {
      float u = (c == 1 || c == 2) ? 1.0f : 0.0f, v = c >= 2 ? 1.0f : 0.0f, p[3], n[3] = {0, 0, 0};
      p[axis] = 0.05f * s; p[(axis + 1) % 3] = 0.1f * u - 0.05f; p[(axis + 2) % 3] = 0.1f * v - 0.05f; n[axis] = s;
      struct BV e = { p[0], p[1], p[2], n[0], n[1], n[2], u, v }; bv[4 * i + c] = e;
    }
    bi[6*i] = 4*i; bi[6*i+1] = 4*i+1; bi[6*i+2] = 4*i+2; bi[6*i+3] = 4*i; bi[6*i+4] = 4*i+2; bi[6*i+5] = 4*i+3;
  }
  IDirect3DVertexBuffer9_Unlock(bvb); IDirect3DIndexBuffer9_Unlock(bib);
  IDirect3DTexture9 *banana = make_texture(dev, 256, 0), *tex[4];
  for (i = 0; i < 4; i++) tex[i] = make_texture(dev, 64, i);
  D3DXMATRIX view, proj, world; D3DXVECTOR3 eye = {0, 3, -5}, at = {0, 0, 0}, up = {0, 1, 0};
  D3DXMatrixLookAtLH(&view, &eye, &at, &up); D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, (float)W / H, 1, 100);
  IDirect3DDevice9_SetTransform(dev, D3DTS_VIEW, &view); IDirect3DDevice9_SetTransform(dev, D3DTS_PROJECTION, &proj);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_CULLMODE, D3DCULL_NONE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_AMBIENT, 0x00202020);
  D3DLIGHT9 l; memset(&l, 0, sizeof l); l.Type = D3DLIGHT_DIRECTIONAL; l.Diffuse.r = l.Diffuse.g = l.Diffuse.b = 1; l.Range = 1000;
  double t0 = 0, start = 0, *each = calloc(frames + 1, sizeof(double)); int counted = 0;
  for (f = 0; f < frames + 3; f++) {
    if (f >= 4) each[f - 4] = now() - start;
    start = now();
    if (f == 3) t0 = start;
    float tm = f * 16.0f;
    IDirect3DDevice9_Clear(dev, 0, 0, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1, 0);
    IDirect3DDevice9_BeginScene(dev);
    if (tut05) {
      /* The SDK's Render(): lighting off (its InitD3D), the world rotation, the texture and its stage states. */
      IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
      D3DXMatrixRotationX(&world, tm / 1000); IDirect3DDevice9_SetTransform(dev, D3DTS_WORLD, &world);
      IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)banana);
      IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
      IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
      IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
      IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAOP, D3DTOP_DISABLE);
      IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
      IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
      IDirect3DDevice9_SetStreamSource(dev, 0, tvb, 0, sizeof(struct TV));
      IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1);
      IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLESTRIP, 0, 2 * 50 - 2);
      IDirect3DDevice9_EndScene(dev);
      if (readback) { D3DLOCKED_RECT lr; IDirect3DDevice9_GetRenderTargetData(dev, rt, sys); IDirect3DSurface9_LockRect(sys, &lr, 0, D3DLOCK_READONLY); IDirect3DSurface9_UnlockRect(sys); }
      if (f >= 3) counted++;
      continue;
    }
    D3DXVECTOR3 dir = { cosf(tm / 350), 1, sinf(tm / 350) }; D3DXVec3Normalize((D3DXVECTOR3*)&l.Direction, &dir);
    IDirect3DDevice9_SetLight(dev, 0, &l); IDirect3DDevice9_LightEnable(dev, 0, TRUE);
    if (!strcmp(scene, "tut04")) {
      D3DMATERIAL9 m; memset(&m, 0, sizeof m); m.Diffuse.r = m.Ambient.r = 1; m.Diffuse.g = m.Ambient.g = 1; m.Diffuse.a = m.Ambient.a = 1;
      IDirect3DDevice9_SetMaterial(dev, &m);
      D3DXMatrixRotationX(&world, tm / 500); IDirect3DDevice9_SetTransform(dev, D3DTS_WORLD, &world);
      IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL);
      IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 98, cyl, sizeof(struct V));
    } else {
      D3DLIGHT9 p = l; p.Type = D3DLIGHT_POINT; p.Position.y = 2; p.Attenuation0 = 1; IDirect3DDevice9_SetLight(dev, 1, &p); IDirect3DDevice9_LightEnable(dev, 1, TRUE);
      D3DLIGHT9 s = p; s.Type = D3DLIGHT_SPOT; s.Direction.x = 0; s.Direction.y = -1; s.Direction.z = 0; s.Theta = 0.5f; s.Phi = 1; s.Falloff = 1;
      IDirect3DDevice9_SetLight(dev, 2, &s); IDirect3DDevice9_LightEnable(dev, 2, TRUE);
      if (boxes) {
        IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, TRUE);
        IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1);
        IDirect3DDevice9_SetStreamSource(dev, 0, bvb, 0, sizeof(struct BV));
        IDirect3DDevice9_SetIndices(dev, bib);
        IDirect3DDevice9_SetTexture(dev, 0, textured ? (IDirect3DBaseTexture9 *)tex[0] : NULL);
      }
      for (i = 0; i < ndraws; i++) {
        D3DMATERIAL9 m; memset(&m, 0, sizeof m); m.Diffuse.r = (i % 7) / 7.0f; m.Diffuse.g = (i % 5) / 5.0f; m.Diffuse.b = 1; m.Diffuse.a = 1;
        IDirect3DDevice9_SetMaterial(dev, &m);
        D3DXMatrixTranslation(&world, (i % 32) / 8.0f - 2, (i / 32 % 32) / 8.0f - 2, (float)(i / 1024));
        IDirect3DDevice9_SetTransform(dev, D3DTS_WORLD, &world);
        if (boxes) {
          if (textured && interval > 0 && i % interval == 0) IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)tex[i / interval % 4]);
          IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 24, 0, 12);
        } else box->lpVtbl->DrawSubset(box, 0);
      }
    }
    IDirect3DDevice9_EndScene(dev);
    if (readback) { D3DLOCKED_RECT lr; IDirect3DDevice9_GetRenderTargetData(dev, rt, sys); IDirect3DSurface9_LockRect(sys, &lr, 0, D3DLOCK_READONLY); IDirect3DSurface9_UnlockRect(sys); }
    if (f >= 3) counted++;
  }
  double t = now() - t0;
  each[frames - 1] = now() - start;
  qsort(each, frames, sizeof(double), by_value);
  if (argc > 8) D3DXSaveSurfaceToFileA(argv[8], D3DXIFF_BMP, sys, NULL, NULL);
  printf("scene=%s size=%dx%d frames=%d draws=%d readback=%d interval=%d ms_per_frame=%.3f median_ms_per_frame=%.3f min_ms_per_frame=%.3f\n",
         scene, W, H, counted, strcmp(scene, "tut04") && !tut05 ? ndraws : 1, readback, textured ? interval : 0,
         1000 * t / counted, 1000 * (frames % 2 ? each[frames / 2] : (each[frames / 2 - 1] + each[frames / 2]) / 2), 1000 * each[0]);
  return 0;
}
