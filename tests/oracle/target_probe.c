/* Render-target and surface-copy probe for a real Direct3D 9: CreateRenderTarget, CreateDepthStencilSurface,
 * Set/GetRenderTarget, Set/GetDepthStencilSurface, render-to-texture, GetRenderTargetData, StretchRect,
 * ColorFill, UpdateSurface and UpdateTexture. Prints "<check> <value>" for each: an HRESULT or a value
 * read back in hex, or for an image its pixels as 8-digit hex D3DCOLORs, row after row. Built and run by
 * tests/oracle/probe_targets.py, its output is tests/oracle/target_probe.txt. A check that crashes the
 * runtime ends the output; the driver reruns the probe, skipping it (argv[1..]). */
#include <windows.h>
#include <d3d9.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;
static HWND window;

static char **skipped;
static int skipped_count;

static int is_skipped(const char *name) {
  int i;
  for (i = 0; i < skipped_count; ++i)
    if (!strcmp(skipped[i], name)) return 1;
  return 0;
}

#define CHECK(name, expr) do { const char *n_ = (name); printf("%s ", n_); fflush(stdout); \
    if (is_skipped(n_)) printf("crash\n"); \
    else printf("%08lx\n", (unsigned long)(DWORD)(expr)); fflush(stdout); } while (0)

static ULONG refs(IUnknown *u) {
  u->lpVtbl->AddRef(u);
  return u->lpVtbl->Release(u);
}

static void release(void *p) {
  if (p) ((IUnknown *)p)->lpVtbl->Release((IUnknown *)p);
}

typedef struct { float x, y, z, rhw; DWORD color; } VERTEX;
typedef struct { float x, y, z, rhw; float u, v; } TVERTEX;

/* A pretransformed quad over [x1, x2) x [y1, y2) in pixels, of one colour. */
static HRESULT quad(float x1, float y1, float x2, float y2, float z, DWORD color) {
  VERTEX v[4] = {
    {x1 - 0.5f, y1 - 0.5f, z, 1.0f, color}, {x2 - 0.5f, y1 - 0.5f, z, 1.0f, color},
    {x1 - 0.5f, y2 - 0.5f, z, 1.0f, color}, {x2 - 0.5f, y2 - 0.5f, z, 1.0f, color},
  };
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
  return IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, v, sizeof(VERTEX));
}

/* A textured quad over the whole w x h target, texture coordinates 0..1, point sampled. */
static HRESULT textured_quad(float w, float h) {
  TVERTEX v[4] = {
    {-0.5f, -0.5f, 0.0f, 1.0f, 0.0f, 0.0f}, {w - 0.5f, -0.5f, 0.0f, 1.0f, 1.0f, 0.0f},
    {-0.5f, h - 0.5f, 0.0f, 1.0f, 0.0f, 1.0f}, {w - 0.5f, h - 0.5f, 0.0f, 1.0f, 1.0f, 1.0f},
  };
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZRHW | D3DFVF_TEX1);
  return IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, v, sizeof(TVERTEX));
}

/* The D3DCOLOR at (x, y) of a render target (through GetRenderTargetData) or of a lockable surface. */
static DWORD pixel(IDirect3DSurface9 *s, int x, int y) {
  D3DSURFACE_DESC desc;
  D3DLOCKED_RECT lr;
  IDirect3DSurface9 *sys = NULL;
  DWORD value;
  if (!s) return 0xdeadbeef;
  IDirect3DSurface9_GetDesc(s, &desc);
  if (desc.Usage & D3DUSAGE_RENDERTARGET) {
    if (FAILED(IDirect3DDevice9_CreateOffscreenPlainSurface(dev, desc.Width, desc.Height, desc.Format,
                                                            D3DPOOL_SYSTEMMEM, &sys, NULL)))
      return 0xdead0001;
    if (FAILED(IDirect3DDevice9_GetRenderTargetData(dev, s, sys))) { release(sys); return 0xdead0002; }
    s = sys;
  }
  if (FAILED(IDirect3DSurface9_LockRect(s, &lr, NULL, D3DLOCK_READONLY))) { release(sys); return 0xdead0003; }
  value = ((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x];
  IDirect3DSurface9_UnlockRect(s);
  release(sys);
  return value;
}

/* The whole surface as "name v v v ..." (w x h D3DCOLORs, row after row). */
static void image(const char *name, IDirect3DSurface9 *s) {
  D3DSURFACE_DESC desc;
  D3DLOCKED_RECT lr;
  IDirect3DSurface9 *sys = NULL;
  UINT x, y;
  printf("%s ", name);
  fflush(stdout);
  if (is_skipped(name) || !s) { printf("crash\n"); return; }
  IDirect3DSurface9_GetDesc(s, &desc);
  if (desc.Usage & D3DUSAGE_RENDERTARGET) {
    IDirect3DDevice9_CreateOffscreenPlainSurface(dev, desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM,
                                                 &sys, NULL);
    IDirect3DDevice9_GetRenderTargetData(dev, s, sys);
    s = sys;
  }
  IDirect3DSurface9_LockRect(s, &lr, NULL, D3DLOCK_READONLY);
  for (y = 0; y < desc.Height; ++y)
    for (x = 0; x < desc.Width; ++x)
      printf("%s%08lx", x || y ? "," : "", (unsigned long)((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x]);
  printf("\n");
  fflush(stdout);
  IDirect3DSurface9_UnlockRect(s);
  release(sys);
}

static IDirect3DSurface9 *rt_of(UINT w, UINT h, D3DFORMAT f, BOOL lockable) {
  IDirect3DSurface9 *s = NULL;
  IDirect3DDevice9_CreateRenderTarget(dev, w, h, f, D3DMULTISAMPLE_NONE, 0, lockable, &s, NULL);
  return s;
}

static IDirect3DSurface9 *ds_of(UINT w, UINT h, D3DFORMAT f) {
  IDirect3DSurface9 *s = NULL;
  IDirect3DDevice9_CreateDepthStencilSurface(dev, w, h, f, D3DMULTISAMPLE_NONE, 0, FALSE, &s, NULL);
  return s;
}

static IDirect3DSurface9 *plain_of(UINT w, UINT h, D3DFORMAT f, D3DPOOL pool) {
  IDirect3DSurface9 *s = NULL;
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, w, h, f, pool, &s, NULL);
  return s;
}

static IDirect3DTexture9 *tex_of(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT f, D3DPOOL pool) {
  IDirect3DTexture9 *t = NULL;
  IDirect3DDevice9_CreateTexture(dev, w, h, levels, usage, f, pool, &t, NULL);
  return t;
}

static IDirect3DSurface9 *level_of(IDirect3DTexture9 *t, UINT level) {
  IDirect3DSurface9 *s = NULL;
  if (t) IDirect3DTexture9_GetSurfaceLevel(t, level, &s);
  return s;
}

static HRESULT create_rt(UINT w, UINT h, D3DFORMAT f, D3DMULTISAMPLE_TYPE ms, DWORD q, BOOL lockable) {
  IDirect3DSurface9 *s = NULL;
  HRESULT hr = IDirect3DDevice9_CreateRenderTarget(dev, w, h, f, ms, q, lockable, &s, NULL);
  release(s);
  return hr;
}

static HRESULT create_ds(UINT w, UINT h, D3DFORMAT f, D3DMULTISAMPLE_TYPE ms, DWORD q, BOOL discard) {
  IDirect3DSurface9 *s = NULL;
  HRESULT hr = IDirect3DDevice9_CreateDepthStencilSurface(dev, w, h, f, ms, q, discard, &s, NULL);
  release(s);
  return hr;
}

static HRESULT create_tex(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT f, D3DPOOL pool) {
  IDirect3DTexture9 *t = NULL;
  HRESULT hr = IDirect3DDevice9_CreateTexture(dev, w, h, levels, usage, f, pool, &t, NULL);
  release(t);
  return hr;
}

static DWORD desc_field(IDirect3DSurface9 *s, int field) {
  D3DSURFACE_DESC d;
  if (!s) return 0xdeadbeef;
  IDirect3DSurface9_GetDesc(s, &d);
  switch (field) {
    case 0: return d.Format;
    case 1: return d.Usage;
    case 2: return d.Pool;
    case 3: return d.Type;
    case 4: return d.MultiSampleType;
    case 5: return d.Width;
    default: return d.Height;
  }
}

static D3DVIEWPORT9 vp;

static DWORD viewport_field(int field) {
  IDirect3DDevice9_GetViewport(dev, &vp);
  switch (field) {
    case 0: return vp.X;
    case 1: return vp.Y;
    case 2: return vp.Width;
    case 3: return vp.Height;
    case 4: return (DWORD)(vp.MinZ * 100.0f);
    default: return (DWORD)(vp.MaxZ * 100.0f);
  }
}

static HRESULT set_viewport(DWORD x, DWORD y, DWORD w, DWORD h) {
  D3DVIEWPORT9 v;
  v.X = x; v.Y = y; v.Width = w; v.Height = h; v.MinZ = 0.25f; v.MaxZ = 0.75f;
  return IDirect3DDevice9_SetViewport(dev, &v);
}

static IDirect3DSurface9 *got;

static HRESULT get_rt(DWORD index) {
  release(got);
  got = NULL;
  return IDirect3DDevice9_GetRenderTarget(dev, index, &got);
}

static HRESULT get_ds(void) {
  release(got);
  got = NULL;
  return IDirect3DDevice9_GetDepthStencilSurface(dev, &got);
}

static HRESULT stretch(IDirect3DSurface9 *src, const RECT *sr, IDirect3DSurface9 *dst, const RECT *dr,
                       D3DTEXTUREFILTERTYPE f) {
  return IDirect3DDevice9_StretchRect(dev, src, sr, dst, dr, f);
}

static HRESULT fill(IDirect3DSurface9 *s, const RECT *r, D3DCOLOR c) {
  return IDirect3DDevice9_ColorFill(dev, s, r, c);
}

/* A 4x4 render target whose 16 pixels are distinct colours (ColorFill of each). */
static IDirect3DSurface9 *pattern_4x4(D3DFORMAT f) {
  IDirect3DSurface9 *s = rt_of(4, 4, f, FALSE);
  int x, y;
  for (y = 0; y < 4; ++y)
    for (x = 0; x < 4; ++x) {
      RECT r = {x, y, x + 1, y + 1};
      fill(s, &r, D3DCOLOR_ARGB(0xff - 0x10 * (x + 4 * y), 0x40 * x + 0x20, 0x40 * y + 0x10, 0x11 * (x + y)));
    }
  return s;
}

/* A system-memory surface of w x h whose pixel (x, y) is base + (y << 8 | x). */
static IDirect3DSurface9 *sysmem_pattern(UINT w, UINT h, D3DFORMAT f, DWORD base) {
  IDirect3DSurface9 *s = plain_of(w, h, f, D3DPOOL_SYSTEMMEM);
  D3DLOCKED_RECT lr;
  UINT x, y;
  if (!s) return NULL;
  IDirect3DSurface9_LockRect(s, &lr, NULL, 0);
  for (y = 0; y < h; ++y)
    for (x = 0; x < w; ++x) ((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x] = base + (y << 8 | x);
  IDirect3DSurface9_UnlockRect(s);
  return s;
}

static void fill_level(IDirect3DTexture9 *t, UINT level, DWORD base) {
  D3DLOCKED_RECT lr;
  D3DSURFACE_DESC d;
  UINT x, y;
  IDirect3DTexture9_GetLevelDesc(t, level, &d);
  IDirect3DTexture9_LockRect(t, level, &lr, NULL, 0);
  for (y = 0; y < d.Height; ++y)
    for (x = 0; x < d.Width; ++x) ((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x] = base + (y << 8 | x);
  IDirect3DTexture9_UnlockRect(t, level);
}

static HRESULT reset_device(void) {
  D3DPRESENT_PARAMETERS pp;
  memset(&pp, 0, sizeof(pp));
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = 64;
  pp.BackBufferHeight = 64;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.EnableAutoDepthStencil = TRUE;
  pp.AutoDepthStencilFormat = D3DFMT_D24S8;
  pp.hDeviceWindow = window;
  return IDirect3DDevice9_Reset(dev, &pp);
}

int main(int argc, char **argv) {
  WNDCLASSA wc;
  D3DPRESENT_PARAMETERS pp;
  D3DCAPS9 caps;
  IDirect3DSurface9 *bb = NULL, *auto_ds = NULL, *rt = NULL, *rt2 = NULL, *big = NULL, *ds = NULL;
  IDirect3DSurface9 *small_ds = NULL, *plain = NULL, *sys = NULL, *s1 = NULL, *s2 = NULL, *pat = NULL;
  IDirect3DTexture9 *rtt = NULL, *mtex = NULL, *dtex = NULL, *systex = NULL, *t1 = NULL;
  IDirect3DCubeTexture9 *cube_sys = NULL, *cube_def = NULL;
  RECT r, r2;
  POINT pt;
  skipped = argv + 1;
  skipped_count = argc - 1;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  memset(&pp, 0, sizeof(pp));
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = 64;
  pp.BackBufferHeight = 64;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.EnableAutoDepthStencil = TRUE;
  pp.AutoDepthStencilFormat = D3DFMT_D24S8;
  pp.hDeviceWindow = window;
  printf("setup %08lx\n", (unsigned long)IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window,
         D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev));
  if (!dev) return 1;
  IDirect3DDevice9_GetDeviceCaps(dev, &caps);
  CHECK("caps_num_simultaneous_rts", caps.NumSimultaneousRTs);
  CHECK("caps_stretch_rect_filter_caps", caps.StretchRectFilterCaps);
  IDirect3DDevice9_GetBackBuffer(dev, 0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZENABLE, D3DZB_FALSE);

  /* --- CreateRenderTarget --- */
  CHECK("crt_x8r8g8b8", create_rt(32, 32, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_a8r8g8b8_lockable", create_rt(32, 32, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, TRUE));
  CHECK("crt_r5g6b5", create_rt(32, 32, D3DFMT_R5G6B5, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_x1r5g5b5", create_rt(32, 32, D3DFMT_X1R5G5B5, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_a1r5g5b5", create_rt(32, 32, D3DFMT_A1R5G5B5, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_a4r4g4b4", create_rt(32, 32, D3DFMT_A4R4G4B4, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_a2r10g10b10", create_rt(32, 32, D3DFMT_A2R10G10B10, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_a16b16g16r16f", create_rt(32, 32, D3DFMT_A16B16G16R16F, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_a32b32g32r32f", create_rt(32, 32, D3DFMT_A32B32G32R32F, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_r32f", create_rt(32, 32, D3DFMT_R32F, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_a8", create_rt(32, 32, D3DFMT_A8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_l8", create_rt(32, 32, D3DFMT_L8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_r8g8b8", create_rt(32, 32, D3DFMT_R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_dxt1", create_rt(32, 32, D3DFMT_DXT1, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_d24s8", create_rt(32, 32, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_unknown", create_rt(32, 32, D3DFMT_UNKNOWN, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_width_0", create_rt(0, 32, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_height_0", create_rt(32, 0, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_16384", create_rt(16384, 4, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_16385", create_rt(16385, 4, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_npot_33x17", create_rt(33, 17, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("crt_quality_1", create_rt(32, 32, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 1, FALSE));
  CHECK("crt_multisample_2", create_rt(32, 32, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_2_SAMPLES, 0, FALSE));
  CHECK("crt_nonmaskable_q0", create_rt(32, 32, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONMASKABLE, 0, FALSE));
  CHECK("crt_multisample_17", create_rt(32, 32, D3DFMT_X8R8G8B8, (D3DMULTISAMPLE_TYPE)17, 0, FALSE));
  rt = rt_of(32, 16, D3DFMT_A8R8G8B8, FALSE);
  CHECK("crt_desc_format", desc_field(rt, 0));
  CHECK("crt_desc_usage", desc_field(rt, 1));
  CHECK("crt_desc_pool", desc_field(rt, 2));
  CHECK("crt_desc_type", desc_field(rt, 3));
  CHECK("crt_desc_multisample", desc_field(rt, 4));
  CHECK("crt_desc_width", desc_field(rt, 5));
  CHECK("crt_desc_height", desc_field(rt, 6));
  CHECK("crt_refs", refs((IUnknown *)rt));
  {
    D3DLOCKED_RECT lr;
    CHECK("crt_lock_not_lockable", IDirect3DSurface9_LockRect(rt, &lr, NULL, 0));
    rt2 = rt_of(8, 8, D3DFMT_A8R8G8B8, TRUE);
    CHECK("crt_lock_lockable", IDirect3DSurface9_LockRect(rt2, &lr, NULL, 0));
    if (rt2) {
      ((DWORD *)lr.pBits)[0] = 0x12345678;
      IDirect3DSurface9_UnlockRect(rt2);
    }
    CHECK("crt_lock_lockable_written", pixel(rt2, 0, 0));
    release(rt2); rt2 = NULL;
  }

  /* --- CreateDepthStencilSurface --- */
  CHECK("cds_d24s8", create_ds(32, 32, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d16", create_ds(32, 32, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d24x8", create_ds(32, 32, D3DFMT_D24X8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d32", create_ds(32, 32, D3DFMT_D32, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d15s1", create_ds(32, 32, D3DFMT_D15S1, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d24x4s4", create_ds(32, 32, D3DFMT_D24X4S4, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d16_lockable", create_ds(32, 32, D3DFMT_D16_LOCKABLE, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d32f_lockable", create_ds(32, 32, D3DFMT_D32F_LOCKABLE, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_d24fs8", create_ds(32, 32, D3DFMT_D24FS8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_x8r8g8b8", create_ds(32, 32, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_unknown", create_ds(32, 32, D3DFMT_UNKNOWN, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_width_0", create_ds(0, 32, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE));
  CHECK("cds_discard", create_ds(32, 32, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, TRUE));
  CHECK("cds_quality_1", create_ds(32, 32, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 1, FALSE));
  CHECK("cds_16385", create_ds(16385, 4, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE));
  ds = ds_of(32, 16, D3DFMT_D24S8);
  CHECK("cds_desc_format", desc_field(ds, 0));
  CHECK("cds_desc_usage", desc_field(ds, 1));
  CHECK("cds_desc_pool", desc_field(ds, 2));
  CHECK("cds_desc_type", desc_field(ds, 3));
  {
    D3DLOCKED_RECT lr;
    CHECK("cds_lock_d24s8", IDirect3DSurface9_LockRect(ds, &lr, NULL, 0));
  }

  /* --- Get/SetRenderTarget --- */
  CHECK("grt_0", get_rt(0));
  CHECK("grt_0_is_back_buffer", got == bb);
  CHECK("grt_1", get_rt(1));
  CHECK("grt_1_null", got == NULL);
  CHECK("grt_4", get_rt(4));
  release(got); got = NULL;
  CHECK("gds", get_ds());
  auto_ds = got; got = NULL;
  CHECK("gds_refs", refs((IUnknown *)auto_ds));
  CHECK("gds_desc_format", desc_field(auto_ds, 0));
  CHECK("gds_desc_usage", desc_field(auto_ds, 1));
  CHECK("refs_rt_before_set", refs((IUnknown *)rt));
  set_viewport(5, 6, 10, 8);
  CHECK("srt_0_rt", IDirect3DDevice9_SetRenderTarget(dev, 0, rt));
  CHECK("refs_rt_after_set", refs((IUnknown *)rt));
  CHECK("srt_viewport_x", viewport_field(0));
  CHECK("srt_viewport_y", viewport_field(1));
  CHECK("srt_viewport_width", viewport_field(2));
  CHECK("srt_viewport_height", viewport_field(3));
  CHECK("srt_viewport_minz_x100", viewport_field(4));
  CHECK("srt_viewport_maxz_x100", viewport_field(5));
  CHECK("grt_0_after_set", get_rt(0));
  CHECK("grt_0_after_set_is_rt", got == rt);
  CHECK("refs_rt_after_get", refs((IUnknown *)rt));
  release(got); got = NULL;
  set_viewport(1, 2, 3, 4);
  CHECK("srt_same_again", IDirect3DDevice9_SetRenderTarget(dev, 0, rt));
  CHECK("srt_same_again_viewport_width", viewport_field(2));
  CHECK("srt_0_null", IDirect3DDevice9_SetRenderTarget(dev, 0, NULL));
  CHECK("srt_1_rt", IDirect3DDevice9_SetRenderTarget(dev, 1, rt));
  CHECK("srt_1_null", IDirect3DDevice9_SetRenderTarget(dev, 1, NULL));
  CHECK("srt_3_null", IDirect3DDevice9_SetRenderTarget(dev, 3, NULL));
  CHECK("srt_4_null", IDirect3DDevice9_SetRenderTarget(dev, 4, NULL));
  CHECK("srt_4_rt", IDirect3DDevice9_SetRenderTarget(dev, 4, rt));
  CHECK("srt_0_depth_surface", IDirect3DDevice9_SetRenderTarget(dev, 0, ds));
  plain = plain_of(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("srt_0_plain_default", IDirect3DDevice9_SetRenderTarget(dev, 0, plain));
  sys = plain_of(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("srt_0_plain_sysmem", IDirect3DDevice9_SetRenderTarget(dev, 0, sys));
  mtex = tex_of(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
  s1 = level_of(mtex, 0);
  CHECK("srt_0_managed_texture_level", IDirect3DDevice9_SetRenderTarget(dev, 0, s1));
  release(s1); s1 = NULL;
  dtex = tex_of(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  s1 = level_of(dtex, 0);
  CHECK("srt_0_default_texture_level", IDirect3DDevice9_SetRenderTarget(dev, 0, s1));
  release(s1); s1 = NULL;
  CHECK("grt_0_after_failures_is_rt", (get_rt(0), got == rt));
  release(got); got = NULL;

  /* --- rendering into a render target: the viewport is the whole target, depth from the auto 64x64 --- */
  CHECK("rt_begin_scene", IDirect3DDevice9_BeginScene(dev));
  CHECK("rt_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0));
  CHECK("rt_clear_zbuffer", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_ZBUFFER, 0, 1.0f, 0));
  CHECK("rt_draw", quad(8, 4, 24, 12, 0.5f, 0xff00ff00));
  CHECK("rt_end_scene", IDirect3DDevice9_EndScene(dev));
  CHECK("rt_pixel_outside", pixel(rt, 2, 2));
  CHECK("rt_pixel_inside", pixel(rt, 16, 8));
  CHECK("rt_pixel_corner", pixel(rt, 31, 15));
  image("rt_image", rt);
  CHECK("gds_while_rt", (get_ds(), got == auto_ds));
  release(got); got = NULL;

  /* --- depth-stencil surfaces --- */
  CHECK("sds_own", IDirect3DDevice9_SetDepthStencilSurface(dev, ds));
  CHECK("gds_own_is_ds", (get_ds(), got == ds));
  release(got); got = NULL;
  CHECK("refs_ds_after_set", refs((IUnknown *)ds));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZENABLE, D3DZB_TRUE);
  IDirect3DDevice9_BeginScene(dev);
  CHECK("ds_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0));
  CHECK("ds_draw_far", quad(0, 0, 32, 16, 0.75f, 0xff0000ff));
  CHECK("ds_draw_near_left", quad(0, 0, 16, 16, 0.25f, 0xffff0000));
  CHECK("ds_draw_middle", quad(0, 0, 32, 16, 0.5f, 0xff00ff00));
  IDirect3DDevice9_EndScene(dev);
  CHECK("ds_pixel_left", pixel(rt, 8, 8));
  CHECK("ds_pixel_right", pixel(rt, 24, 8));
  CHECK("sds_rt_surface", IDirect3DDevice9_SetDepthStencilSurface(dev, rt));
  CHECK("sds_plain", IDirect3DDevice9_SetDepthStencilSurface(dev, plain));
  CHECK("gds_after_failures_is_ds", (get_ds(), got == ds));
  release(got); got = NULL;
  CHECK("sds_null", IDirect3DDevice9_SetDepthStencilSurface(dev, NULL));
  CHECK("gds_null", get_ds());
  CHECK("gds_null_is_null", got == NULL);
  CHECK("nods_clear_zbuffer", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_ZBUFFER, 0, 1.0f, 0));
  CHECK("nods_clear_stencil", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_STENCIL, 0, 1.0f, 0));
  CHECK("nods_clear_target", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("nods_draw_far", quad(0, 0, 32, 16, 0.75f, 0xff0000ff));
  CHECK("nods_draw_near_left", quad(0, 0, 16, 16, 0.25f, 0xffff0000));
  IDirect3DDevice9_EndScene(dev);
  CHECK("nods_pixel_left", pixel(rt, 8, 8));
  CHECK("nods_pixel_right", pixel(rt, 24, 8));
  /* a depth surface smaller than the render target */
  small_ds = ds_of(16, 8, D3DFMT_D24S8);
  CHECK("sds_smaller", IDirect3DDevice9_SetDepthStencilSurface(dev, small_ds));
  CHECK("smallds_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("smallds_draw", quad(0, 0, 32, 16, 0.5f, 0xff00ff00));
  IDirect3DDevice9_EndScene(dev);
  CHECK("smallds_pixel_inside", pixel(rt, 4, 4));
  CHECK("smallds_pixel_outside", pixel(rt, 24, 12));
  /* a depth surface larger than the render target: the auto 64x64 one */
  CHECK("sds_auto", IDirect3DDevice9_SetDepthStencilSurface(dev, auto_ds));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("bigds_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 0.5f, 0));
  CHECK("bigds_draw_far", quad(0, 0, 32, 16, 0.75f, 0xff0000ff));
  CHECK("bigds_draw_near", quad(0, 0, 16, 16, 0.25f, 0xffff0000));
  IDirect3DDevice9_EndScene(dev);
  CHECK("bigds_pixel_left", pixel(rt, 8, 8));
  CHECK("bigds_pixel_right", pixel(rt, 24, 8));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZENABLE, D3DZB_FALSE);

  /* --- back to the back buffer --- */
  CHECK("srt_back_buffer", IDirect3DDevice9_SetRenderTarget(dev, 0, bb));
  CHECK("srt_back_buffer_viewport_width", viewport_field(2));
  CHECK("srt_back_buffer_viewport_height", viewport_field(3));
  CHECK("refs_rt_after_unset", refs((IUnknown *)rt));

  /* --- render-target textures --- */
  CHECK("ctex_rt_default", create_tex(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("ctex_rt_x8r8g8b8", create_tex(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("ctex_rt_r5g6b5", create_tex(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_R5G6B5, D3DPOOL_DEFAULT));
  CHECK("ctex_rt_a16b16g16r16f", create_tex(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A16B16G16R16F,
                                            D3DPOOL_DEFAULT));
  CHECK("ctex_rt_levels_0", create_tex(16, 16, 0, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("ctex_rt_autogen", create_tex(16, 16, 0, D3DUSAGE_RENDERTARGET | D3DUSAGE_AUTOGENMIPMAP,
                                      D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  rtt = tex_of(16, 16, 2, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  s1 = level_of(rtt, 0);
  CHECK("rtt_level_desc_usage", desc_field(s1, 1));
  CHECK("rtt_level_desc_pool", desc_field(s1, 2));
  CHECK("srt_rtt_level_0", IDirect3DDevice9_SetRenderTarget(dev, 0, s1));
  CHECK("srt_rtt_viewport_width", viewport_field(2));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("rtt_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0));
  CHECK("rtt_draw", quad(0, 0, 8, 16, 0.5f, 0x80ff0000));
  IDirect3DDevice9_EndScene(dev);
  image("rtt_level_0_image", s1);
  s2 = level_of(rtt, 1);
  CHECK("srt_rtt_level_1", IDirect3DDevice9_SetRenderTarget(dev, 0, s2));
  CHECK("srt_rtt_level_1_viewport_width", viewport_field(2));
  CHECK("rtt_level_1_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0));
  CHECK("rtt_level_1_pixel", pixel(s2, 3, 3));
  IDirect3DDevice9_SetRenderTarget(dev, 0, bb);
  /* sample the texture in a later draw: point sampled, level 0 */
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)rtt);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MIPFILTER, D3DTEXF_NONE);
  IDirect3DDevice9_BeginScene(dev);
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
  CHECK("rtt_sample_draw", textured_quad(64, 64));
  IDirect3DDevice9_EndScene(dev);
  CHECK("rtt_sample_left", pixel(bb, 10, 32));
  CHECK("rtt_sample_right", pixel(bb, 50, 32));
  /* render again into the texture, then sample again */
  IDirect3DDevice9_SetTexture(dev, 0, NULL);
  IDirect3DDevice9_SetRenderTarget(dev, 0, s1);
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xffffff00, 1.0f, 0);
  IDirect3DDevice9_SetRenderTarget(dev, 0, bb);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)rtt);
  IDirect3DDevice9_BeginScene(dev);
  textured_quad(64, 64);
  IDirect3DDevice9_EndScene(dev);
  CHECK("rtt_resample_left", pixel(bb, 10, 32));
  IDirect3DDevice9_SetTexture(dev, 0, NULL);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
  release(s2); s2 = NULL;
  release(s1); s1 = NULL;

  /* --- GetRenderTargetData --- */
  release(sys);
  sys = plain_of(32, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("grtd_rt", IDirect3DDevice9_GetRenderTargetData(dev, rt, sys));
  s1 = plain_of(32, 16, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("grtd_rt_other_format", IDirect3DDevice9_GetRenderTargetData(dev, rt, s1));
  release(s1);
  s1 = plain_of(16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("grtd_rt_other_size", IDirect3DDevice9_GetRenderTargetData(dev, rt, s1));
  release(s1);
  s1 = plain_of(32, 16, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("grtd_dest_default", IDirect3DDevice9_GetRenderTargetData(dev, rt, s1));
  release(s1);
  s1 = plain_of(32, 16, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
  CHECK("grtd_dest_scratch", IDirect3DDevice9_GetRenderTargetData(dev, rt, s1));
  release(s1); s1 = NULL;
  CHECK("grtd_src_sysmem", IDirect3DDevice9_GetRenderTargetData(dev, sys, sys));
  s1 = plain_of(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("grtd_src_plain_default", IDirect3DDevice9_GetRenderTargetData(dev, plain, s1));
  systex = tex_of(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
  s2 = level_of(systex, 0);
  s1 = (release(s1), level_of(rtt, 0));
  CHECK("grtd_rtt_to_sysmem_texture_level", IDirect3DDevice9_GetRenderTargetData(dev, s1, s2));
  CHECK("grtd_rtt_to_sysmem_texture_level_pixel", pixel(s2, 1, 1));
  release(s2); s2 = NULL;
  release(s1); s1 = NULL;
  CHECK("grtd_null_dest", IDirect3DDevice9_GetRenderTargetData(dev, rt, NULL));
  CHECK("grtd_depth_src", IDirect3DDevice9_GetRenderTargetData(dev, ds, sys));

  /* --- ColorFill --- */
  CHECK("cf_rt", fill(rt, NULL, 0x80102030));
  CHECK("cf_rt_pixel", pixel(rt, 5, 5));
  SetRect(&r, 2, 3, 6, 5);
  CHECK("cf_rt_rect", fill(rt, &r, 0xff405060));
  CHECK("cf_rt_rect_pixel_in", pixel(rt, 2, 3));
  CHECK("cf_rt_rect_pixel_last", pixel(rt, 5, 4));
  CHECK("cf_rt_rect_pixel_out", pixel(rt, 6, 5));
  SetRect(&r, 30, 10, 33, 12);
  CHECK("cf_rect_outside", fill(rt, &r, 0xff000000));
  SetRect(&r, 4, 4, 4, 8);
  CHECK("cf_rect_empty", fill(rt, &r, 0xff000000));
  SetRect(&r, 6, 4, 4, 8);
  CHECK("cf_rect_inverted", fill(rt, &r, 0xff000000));
  CHECK("cf_back_buffer", fill(bb, NULL, 0xff112233));
  CHECK("cf_back_buffer_pixel", pixel(bb, 0, 0));
  CHECK("cf_plain_default", fill(plain, NULL, 0xff445566));
  CHECK("cf_plain_default_pixel", pixel(plain, 3, 3));
  CHECK("cf_plain_sysmem", fill(sys, NULL, 0xff445566));
  s1 = level_of(rtt, 0);
  CHECK("cf_rtt_level", fill(s1, NULL, 0xff778899));
  CHECK("cf_rtt_level_pixel", pixel(s1, 7, 7));
  release(s1);
  s1 = level_of(mtex, 0);
  CHECK("cf_managed_texture_level", fill(s1, NULL, 0xff778899));
  release(s1);
  s1 = level_of(dtex, 0);
  CHECK("cf_default_texture_level", fill(s1, NULL, 0xff778899));
  release(s1); s1 = NULL;
  CHECK("cf_depth", fill(ds, NULL, 0));
  s1 = rt_of(8, 8, D3DFMT_X8R8G8B8, FALSE);
  CHECK("cf_x8r8g8b8", fill(s1, NULL, 0x40a0b0c0));
  CHECK("cf_x8r8g8b8_pixel", pixel(s1, 1, 1));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("cf_in_scene", fill(s1, NULL, 0xff010203));
  IDirect3DDevice9_EndScene(dev);
  release(s1); s1 = NULL;

  /* --- StretchRect: which pairs --- */
  rt2 = rt_of(32, 16, D3DFMT_A8R8G8B8, FALSE);
  s1 = level_of(rtt, 0);
  CHECK("sr_rt_to_rt", stretch(rt, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_rt_to_rt_pixel", pixel(rt2, 2, 3));
  CHECK("sr_rt_to_back_buffer", stretch(rt, NULL, bb, NULL, D3DTEXF_NONE));
  CHECK("sr_back_buffer_to_rt", stretch(bb, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_rt_to_rtt", stretch(rt, NULL, s1, NULL, D3DTEXF_NONE));
  CHECK("sr_rtt_to_rt", stretch(s1, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_plain_default_to_rt", stretch(plain, NULL, rt2, NULL, D3DTEXF_NONE));
  s2 = plain_of(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("sr_plain_default_to_plain_default", stretch(plain, NULL, s2, NULL, D3DTEXF_NONE));
  CHECK("sr_plain_default_to_plain_default_pixel", pixel(s2, 3, 3));
  release(s2);
  s2 = plain_of(32, 32, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("sr_plain_default_stretched_to_plain_default", stretch(plain, NULL, s2, NULL, D3DTEXF_NONE));
  CHECK("sr_rt_to_plain_default", stretch(rt, NULL, s2, NULL, D3DTEXF_NONE));
  release(s2); s2 = NULL;
  CHECK("sr_sysmem_to_rt", stretch(sys, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_rt_to_sysmem", stretch(rt, NULL, sys, NULL, D3DTEXF_NONE));
  s2 = level_of(mtex, 0);
  CHECK("sr_managed_texture_level_to_rt", stretch(s2, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_rt_to_managed_texture_level", stretch(rt, NULL, s2, NULL, D3DTEXF_NONE));
  release(s2);
  s2 = level_of(dtex, 0);
  CHECK("sr_default_texture_level_to_rt", stretch(s2, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_rt_to_default_texture_level", stretch(rt, NULL, s2, NULL, D3DTEXF_NONE));
  release(s2); s2 = NULL;
  CHECK("sr_same_surface", stretch(rt, NULL, rt, NULL, D3DTEXF_NONE));
  SetRect(&r, 0, 0, 8, 8); SetRect(&r2, 16, 0, 24, 8);
  CHECK("sr_same_surface_disjoint", stretch(rt, &r, rt, &r2, D3DTEXF_NONE));
  CHECK("sr_null_source", stretch(NULL, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_filter_point", stretch(rt, NULL, rt2, NULL, D3DTEXF_POINT));
  CHECK("sr_filter_linear", stretch(rt, NULL, rt2, NULL, D3DTEXF_LINEAR));
  CHECK("sr_filter_anisotropic", stretch(rt, NULL, rt2, NULL, D3DTEXF_ANISOTROPIC));
  CHECK("sr_filter_gaussian", stretch(rt, NULL, rt2, NULL, D3DTEXF_GAUSSIANQUAD));
  CHECK("sr_filter_0x55", stretch(rt, NULL, rt2, NULL, (D3DTEXTUREFILTERTYPE)0x55));
  SetRect(&r, 0, 0, 33, 8);
  CHECK("sr_src_rect_outside", stretch(rt, &r, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_dst_rect_outside", stretch(rt, NULL, rt2, &r, D3DTEXF_NONE));
  SetRect(&r, 4, 4, 4, 8);
  CHECK("sr_src_rect_empty", stretch(rt, &r, rt2, NULL, D3DTEXF_NONE));
  SetRect(&r, 8, 4, 4, 8);
  CHECK("sr_src_rect_inverted", stretch(rt, &r, rt2, NULL, D3DTEXF_NONE));
  SetRect(&r, -1, 0, 4, 4);
  CHECK("sr_src_rect_negative", stretch(rt, &r, rt2, NULL, D3DTEXF_NONE));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("sr_in_scene", stretch(rt, NULL, rt2, NULL, D3DTEXF_NONE));
  IDirect3DDevice9_EndScene(dev);
  s2 = rt_of(32, 16, D3DFMT_X8R8G8B8, FALSE);
  CHECK("sr_a8r8g8b8_to_x8r8g8b8", stretch(rt, NULL, s2, NULL, D3DTEXF_NONE));
  release(s2);
  s2 = rt_of(32, 16, D3DFMT_R5G6B5, FALSE);
  CHECK("sr_a8r8g8b8_to_r5g6b5", stretch(rt, NULL, s2, NULL, D3DTEXF_NONE));
  release(s2); s2 = NULL;
  small_ds = (release(small_ds), ds_of(32, 16, D3DFMT_D24S8));
  CHECK("sr_ds_to_ds", stretch(ds, NULL, small_ds, NULL, D3DTEXF_NONE));
  SetRect(&r, 0, 0, 8, 8);
  CHECK("sr_ds_to_ds_rect", stretch(ds, &r, small_ds, &r, D3DTEXF_NONE));
  CHECK("sr_ds_to_ds_point", stretch(ds, NULL, small_ds, NULL, D3DTEXF_POINT));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("sr_ds_to_ds_in_scene", stretch(ds, NULL, small_ds, NULL, D3DTEXF_NONE));
  IDirect3DDevice9_EndScene(dev);
  CHECK("sr_ds_to_rt", stretch(ds, NULL, rt2, NULL, D3DTEXF_NONE));
  CHECK("sr_rt_to_ds", stretch(rt, NULL, ds, NULL, D3DTEXF_NONE));
  release(s1); s1 = NULL;

  /* --- StretchRect: the pixels --- */
  pat = pattern_4x4(D3DFMT_A8R8G8B8);
  image("sr_pattern", pat);
  s1 = rt_of(16, 16, D3DFMT_A8R8G8B8, FALSE);
  CHECK("sr_up_point", stretch(pat, NULL, s1, NULL, D3DTEXF_POINT));
  image("sr_up_point_image", s1);
  CHECK("sr_up_none", stretch(pat, NULL, s1, NULL, D3DTEXF_NONE));
  image("sr_up_none_image", s1);
  CHECK("sr_up_linear", stretch(pat, NULL, s1, NULL, D3DTEXF_LINEAR));
  image("sr_up_linear_image", s1);
  s2 = rt_of(3, 2, D3DFMT_A8R8G8B8, FALSE);
  CHECK("sr_down_point", stretch(s1, NULL, s2, NULL, D3DTEXF_POINT));
  image("sr_down_point_image", s2);
  CHECK("sr_down_linear", stretch(pat, NULL, s2, NULL, D3DTEXF_LINEAR));
  image("sr_down_linear_image", s2);
  release(s2); s2 = NULL;
  fill(s1, NULL, 0xff000000);
  SetRect(&r, 1, 1, 3, 4); SetRect(&r2, 5, 2, 11, 8);
  CHECK("sr_rects_point", stretch(pat, &r, s1, &r2, D3DTEXF_POINT));
  image("sr_rects_point_image", s1);
  fill(s1, NULL, 0xff000000);
  CHECK("sr_rects_linear", stretch(pat, &r, s1, &r2, D3DTEXF_LINEAR));
  image("sr_rects_linear_image", s1);
  fill(s1, NULL, 0xff000000);
  SetRect(&r, 0, 0, 2, 2); SetRect(&r2, 3, 3, 5, 5);
  CHECK("sr_rects_copy", stretch(pat, &r, s1, &r2, D3DTEXF_NONE));
  image("sr_rects_copy_image", s1);
  SetRect(&r2, 4, 4, 8, 8);
  CHECK("sr_dst_rect_only", stretch(pat, NULL, s1, &r2, D3DTEXF_POINT));
  image("sr_dst_rect_only_image", s1);
  fill(s1, NULL, 0xff000000);
  SetRect(&r, 0, 0, 2, 2);
  CHECK("sr_src_rect_only", stretch(pat, &r, s1, NULL, D3DTEXF_POINT));
  image("sr_src_rect_only_image", s1);
  SetRect(&r, 2, 0, 0, 2);
  SetRect(&r2, 0, 0, 4, 4);
  CHECK("sr_src_rect_mirrored", stretch(pat, &r, s1, &r2, D3DTEXF_POINT));
  release(s1); s1 = NULL;

  /* --- UpdateSurface --- */
  release(sys);
  sys = sysmem_pattern(8, 8, D3DFMT_A8R8G8B8, 0xff000000);
  s1 = plain_of(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("us_sysmem_to_plain_default", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s1, NULL));
  CHECK("us_sysmem_to_plain_default_pixel", pixel(s1, 3, 5));
  rt2 = (release(rt2), rt_of(8, 8, D3DFMT_A8R8G8B8, FALSE));
  CHECK("us_sysmem_to_rt", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, rt2, NULL));
  CHECK("us_sysmem_to_rt_pixel", pixel(rt2, 7, 1));
  fill(rt2, NULL, 0xff000000);
  SetRect(&r, 1, 2, 4, 4);
  pt.x = 5; pt.y = 6;
  CHECK("us_rect_point", IDirect3DDevice9_UpdateSurface(dev, sys, &r, rt2, &pt));
  image("us_rect_point_image", rt2);
  pt.x = 6; pt.y = 6;
  CHECK("us_rect_point_beyond", IDirect3DDevice9_UpdateSurface(dev, sys, &r, rt2, &pt));
  CHECK("us_point_only", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, rt2, &pt));
  SetRect(&r, 0, 0, 9, 4);
  CHECK("us_rect_outside", IDirect3DDevice9_UpdateSurface(dev, sys, &r, rt2, NULL));
  SetRect(&r, 2, 2, 2, 4);
  CHECK("us_rect_empty", IDirect3DDevice9_UpdateSurface(dev, sys, &r, rt2, NULL));
  s2 = rt_of(16, 16, D3DFMT_A8R8G8B8, FALSE);
  CHECK("us_smaller_into_larger", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  CHECK("us_smaller_into_larger_pixel", pixel(s2, 7, 7));
  release(s2);
  s2 = rt_of(4, 4, D3DFMT_A8R8G8B8, FALSE);
  CHECK("us_larger_into_smaller", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  release(s2);
  s2 = plain_of(8, 8, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("us_format_mismatch", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  release(s2);
  CHECK("us_default_to_default", IDirect3DDevice9_UpdateSurface(dev, s1, NULL, rt2, NULL));
  s2 = plain_of(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("us_sysmem_to_sysmem", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  release(s2);
  s2 = plain_of(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
  CHECK("us_scratch_to_default", IDirect3DDevice9_UpdateSurface(dev, s2, NULL, s1, NULL));
  release(s2);
  t1 = tex_of(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  s2 = level_of(t1, 0);
  CHECK("us_sysmem_to_default_texture_level", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  release(s2); release(t1); t1 = NULL;
  t1 = tex_of(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  s2 = level_of(t1, 0);
  CHECK("us_sysmem_to_rtt_level", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  CHECK("us_sysmem_to_rtt_level_pixel", pixel(s2, 2, 6));
  release(s2); release(t1); t1 = NULL;
  t1 = tex_of(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
  s2 = level_of(t1, 0);
  CHECK("us_sysmem_to_managed_texture_level", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  release(s2); release(t1); t1 = NULL;
  s2 = ds_of(8, 8, D3DFMT_D24S8);
  CHECK("us_sysmem_to_depth", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, s2, NULL));
  release(s2); s2 = NULL;
  IDirect3DDevice9_BeginScene(dev);
  CHECK("us_in_scene", IDirect3DDevice9_UpdateSurface(dev, sys, NULL, rt2, NULL));
  IDirect3DDevice9_EndScene(dev);
  release(s1); s1 = NULL;

  /* --- UpdateTexture --- */
  release(systex);
  systex = tex_of(16, 16, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
  fill_level(systex, 0, 0xff000000);
  fill_level(systex, 1, 0xff100000);
  fill_level(systex, 2, 0xff200000);
  t1 = tex_of(16, 16, 3, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_sysmem_to_default", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                              (IDirect3DBaseTexture9 *)t1));
  s1 = level_of(t1, 0); CHECK("ut_level_0_pixel", pixel(s1, 5, 3)); release(s1);
  s1 = level_of(t1, 1); CHECK("ut_level_1_pixel", pixel(s1, 5, 3)); release(s1);
  s1 = level_of(t1, 2); CHECK("ut_level_2_pixel", pixel(s1, 3, 2)); release(s1);
  s1 = NULL;
  release(t1);
  t1 = tex_of(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_dest_fewer_levels", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                              (IDirect3DBaseTexture9 *)t1));
  s1 = level_of(t1, 0); CHECK("ut_dest_fewer_levels_pixel", pixel(s1, 5, 3)); release(s1); s1 = NULL;
  release(t1);
  t1 = tex_of(8, 8, 2, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_dest_smaller", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                         (IDirect3DBaseTexture9 *)t1));
  s1 = level_of(t1, 0); CHECK("ut_dest_smaller_pixel", pixel(s1, 5, 3)); release(s1); s1 = NULL;
  release(t1);
  t1 = tex_of(32, 32, 4, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_dest_larger", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                        (IDirect3DBaseTexture9 *)t1));
  release(t1);
  t1 = tex_of(16, 16, 4, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_dest_more_levels", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                             (IDirect3DBaseTexture9 *)t1));
  release(t1);
  t1 = tex_of(16, 8, 2, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_dest_other_size", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                             (IDirect3DBaseTexture9 *)t1));
  release(t1);
  t1 = tex_of(16, 16, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_sysmem_to_default_plain_texture", IDirect3DDevice9_UpdateTexture(dev,
        (IDirect3DBaseTexture9 *)systex, (IDirect3DBaseTexture9 *)t1));
  CHECK("ut_default_to_default", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)t1,
                                                               (IDirect3DBaseTexture9 *)dtex));
  release(t1);
  t1 = tex_of(16, 16, 3, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("ut_format_mismatch", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                            (IDirect3DBaseTexture9 *)t1));
  release(t1);
  t1 = tex_of(16, 16, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("ut_sysmem_to_sysmem", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                             (IDirect3DBaseTexture9 *)t1));
  release(t1);
  t1 = tex_of(16, 16, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
  CHECK("ut_sysmem_to_managed", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                              (IDirect3DBaseTexture9 *)t1));
  CHECK("ut_managed_to_default", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)t1,
                                                               (IDirect3DBaseTexture9 *)dtex));
  release(t1); t1 = NULL;
  CHECK("ut_null_source", IDirect3DDevice9_UpdateTexture(dev, NULL, (IDirect3DBaseTexture9 *)dtex));
  CHECK("ut_null_dest", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex, NULL));
  IDirect3DDevice9_CreateCubeTexture(dev, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &cube_sys, NULL);
  IDirect3DDevice9_CreateCubeTexture(dev, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT,
                                     &cube_def, NULL);
  CHECK("ut_cube", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)cube_sys,
                                                  (IDirect3DBaseTexture9 *)cube_def));
  CHECK("ut_cube_to_2d", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)cube_sys,
                                                        (IDirect3DBaseTexture9 *)dtex));
  {
    IDirect3DSurface9 *face = NULL;
    if (cube_def) IDirect3DCubeTexture9_GetCubeMapSurface(cube_def, D3DCUBEMAP_FACE_NEGATIVE_Y, 0, &face);
    CHECK("srt_cube_face", IDirect3DDevice9_SetRenderTarget(dev, 0, face));
    CHECK("cube_face_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xff123456, 1.0f, 0));
    CHECK("cube_face_pixel", pixel(face, 1, 1));
    IDirect3DDevice9_SetRenderTarget(dev, 0, bb);
    release(face);
  }
  IDirect3DDevice9_BeginScene(dev);
  CHECK("ut_in_scene", IDirect3DDevice9_UpdateTexture(dev, (IDirect3DBaseTexture9 *)systex,
                                                      (IDirect3DBaseTexture9 *)rtt));
  IDirect3DDevice9_EndScene(dev);
  release(cube_sys); release(cube_def);

  /* --- Reset with render targets alive --- */
  CHECK("reset_with_render_target", reset_device());
  release(rt); release(rt2); release(ds); release(small_ds); release(plain); release(rtt); release(dtex);
  release(pat);
  rt = rt2 = ds = small_ds = plain = pat = NULL;
  rtt = dtex = NULL;
  release(bb); bb = NULL;
  CHECK("reset_holding_auto_depth_stencil", reset_device());
  release(auto_ds); auto_ds = NULL;
  CHECK("reset_after_release", reset_device());
  CHECK("after_reset_grt_0", get_rt(0));
  release(got); got = NULL;
  CHECK("after_reset_gds", get_ds());
  release(got); got = NULL;
  release(sys); release(mtex); release(systex);
  return 0;
}
