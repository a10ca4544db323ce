/* Texture probe for a real Direct3D 9: CreateTexture / CreateCubeTexture with bad and borderline
 * arguments, level counts, pitches, LockRect / UnlockRect of levels, faces and rectangles, LOD, priority
 * and reference counts of textures and their surfaces, and what a V8U8 texel reads in the fixed-function
 * cascade. Prints "<check> <value>" (hex) for each. Built and run by tests/golden/probe_textures.py; its
 * output is tests/golden/texture_probe.hr, read by tests/test_textures.py. A check that crashes the
 * runtime ends the output; the driver reruns from the next one (argv[1]). */
#include <windows.h>
#include <d3d9.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;
static HWND window;
static int first, index;

static void report(const char *name, unsigned long value) {
  printf("%s %08lx\n", name, value);
  fflush(stdout);
}

#define CHECK(name, expr) do { if (index++ >= first) report(name, (unsigned long)(expr)); } while (0)

static HRESULT tex(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT fmt, D3DPOOL pool) {
  IDirect3DTexture9 *t = NULL;
  HRESULT hr = IDirect3DDevice9_CreateTexture(dev, w, h, levels, usage, fmt, pool, &t, NULL);
  if (SUCCEEDED(hr)) IDirect3DTexture9_Release(t);
  return hr;
}

/* The level count of a texture created with these arguments, 0xdead0000 | low word of the HRESULT if
 * creation fails. */
static unsigned long levels_of(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT fmt, D3DPOOL pool) {
  IDirect3DTexture9 *t = NULL;
  unsigned long n;
  HRESULT hr = IDirect3DDevice9_CreateTexture(dev, w, h, levels, usage, fmt, pool, &t, NULL);
  if (FAILED(hr)) return 0xdead0000ul | (hr & 0xffff);
  n = IDirect3DTexture9_GetLevelCount(t);
  IDirect3DTexture9_Release(t);
  return n;
}

static HRESULT cube(UINT edge, UINT levels, DWORD usage, D3DFORMAT fmt, D3DPOOL pool) {
  IDirect3DCubeTexture9 *t = NULL;
  HRESULT hr = IDirect3DDevice9_CreateCubeTexture(dev, edge, levels, usage, fmt, pool, &t, NULL);
  if (SUCCEEDED(hr)) IDirect3DCubeTexture9_Release(t);
  return hr;
}

static unsigned long cube_levels(UINT edge, UINT levels, DWORD usage, D3DFORMAT fmt, D3DPOOL pool) {
  IDirect3DCubeTexture9 *t = NULL;
  unsigned long n;
  HRESULT hr = IDirect3DDevice9_CreateCubeTexture(dev, edge, levels, usage, fmt, pool, &t, NULL);
  if (FAILED(hr)) return 0xdead0000ul | (hr & 0xffff);
  n = IDirect3DCubeTexture9_GetLevelCount(t);
  IDirect3DCubeTexture9_Release(t);
  return n;
}

static IDirect3DTexture9 *make(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT fmt, D3DPOOL pool) {
  IDirect3DTexture9 *t = NULL;
  if (FAILED(IDirect3DDevice9_CreateTexture(dev, w, h, levels, usage, fmt, pool, &t, NULL))) return NULL;
  return t;
}

/* The pitch of level `level` of a w x h texture of `fmt`, 0xdead0000 | HRESULT low word on failure. */
static unsigned long pitch_of(UINT w, UINT h, UINT level, D3DFORMAT fmt) {
  IDirect3DTexture9 *t = make(w, h, 0, 0, fmt, D3DPOOL_MANAGED);
  D3DLOCKED_RECT lr;
  HRESULT hr;
  if (!t) return 0xdeadffff;
  hr = IDirect3DTexture9_LockRect(t, level, &lr, NULL, 0);
  if (FAILED(hr)) {
    IDirect3DTexture9_Release(t);
    return 0xdead0000ul | (hr & 0xffff);
  }
  IDirect3DTexture9_UnlockRect(t, level);
  IDirect3DTexture9_Release(t);
  return (unsigned long)lr.Pitch;
}

/* Byte offset of the locked rectangle's pBits from the whole level's, 0xdead0000 | HRESULT low word
 * when the rectangle lock fails. */
static unsigned long rect_offset(UINT w, UINT h, D3DFORMAT fmt, D3DPOOL pool, DWORD usage, LONG l, LONG t_,
                                 LONG r, LONG b) {
  IDirect3DTexture9 *t = make(w, h, 1, usage, fmt, pool);
  D3DLOCKED_RECT whole, part;
  RECT rect = {l, t_, r, b};
  HRESULT hr;
  if (!t) return 0xdeadffff;
  if (FAILED(IDirect3DTexture9_LockRect(t, 0, &whole, NULL, 0))) {
    IDirect3DTexture9_Release(t);
    return 0xdeadfffe;
  }
  IDirect3DTexture9_UnlockRect(t, 0);
  hr = IDirect3DTexture9_LockRect(t, 0, &part, &rect, 0);
  if (FAILED(hr)) {
    IDirect3DTexture9_Release(t);
    return 0xdead0000ul | (hr & 0xffff);
  }
  IDirect3DTexture9_UnlockRect(t, 0);
  IDirect3DTexture9_Release(t);
  return (unsigned long)((BYTE *)part.pBits - (BYTE *)whole.pBits);
}

static HRESULT lock_hr(IDirect3DTexture9 *t, UINT level, const RECT *rect, DWORD flags) {
  D3DLOCKED_RECT lr;
  return IDirect3DTexture9_LockRect(t, level, &lr, rect, flags);
}

static unsigned long refs(IUnknown *u) {
  u->lpVtbl->AddRef(u);
  return u->lpVtbl->Release(u);
}

static D3DPRESENT_PARAMETERS params(UINT w, UINT h) {
  D3DPRESENT_PARAMETERS pp;
  memset(&pp, 0, sizeof(pp));
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = w;
  pp.BackBufferHeight = h;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.EnableAutoDepthStencil = TRUE;
  pp.AutoDepthStencilFormat = D3DFMT_D24S8;
  pp.hDeviceWindow = window;
  return pp;
}

/* Draws a full-target quad with stage 0 = SELECTARG1(TEXTURE) of a 1x1 texture of `fmt` holding `texel`
 * (its first bytes), and returns the centre pixel as X8R8G8B8. */
static unsigned long sampled(D3DFORMAT fmt, DWORD texel, DWORD colorop, DWORD arg) {
  struct { float x, y, z, rhw; float u, v; } quad[4] = {
      {-0.5f, -0.5f, 0.5f, 1, 0, 0}, {15.5f, -0.5f, 0.5f, 1, 1, 0},
      {-0.5f, 15.5f, 0.5f, 1, 0, 1}, {15.5f, 15.5f, 0.5f, 1, 1, 1}};
  IDirect3DTexture9 *t = make(1, 1, 1, 0, fmt, D3DPOOL_MANAGED);
  IDirect3DSurface9 *rt = NULL, *copy = NULL;
  D3DLOCKED_RECT lr;
  unsigned long pixel;
  if (!t) return 0xdeadffff;
  IDirect3DTexture9_LockRect(t, 0, &lr, NULL, 0);
  memcpy(lr.pBits, &texel, fmt == D3DFMT_V8U8 ? 2 : 4);
  IDirect3DTexture9_UnlockRect(t, 0);
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xff808080, 1.0f, 0);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZENABLE, FALSE);
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZRHW | D3DFVF_TEX1);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)t);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, colorop);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, arg);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
  IDirect3DDevice9_BeginScene(dev);
  IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, sizeof(quad[0]));
  IDirect3DDevice9_EndScene(dev);
  IDirect3DDevice9_SetTexture(dev, 0, NULL);
  IDirect3DTexture9_Release(t);
  IDirect3DDevice9_GetRenderTarget(dev, 0, &rt);
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 16, 16, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &copy, NULL);
  IDirect3DDevice9_GetRenderTargetData(dev, rt, copy);
  IDirect3DSurface9_LockRect(copy, &lr, NULL, D3DLOCK_READONLY);
  pixel = ((DWORD *)((BYTE *)lr.pBits + 8 * lr.Pitch))[8] & 0xffffff;
  IDirect3DSurface9_UnlockRect(copy);
  IDirect3DSurface9_Release(copy);
  IDirect3DSurface9_Release(rt);
  return pixel;
}

int main(int argc, char **argv) {
  WNDCLASSA wc;
  D3DCAPS9 caps;
  IDirect3DTexture9 *t;
  IDirect3DCubeTexture9 *c;
  IDirect3DSurface9 *s, *s2;
  D3DSURFACE_DESC desc;
  D3DLOCKED_RECT lr;
  RECT inside = {1, 1, 3, 3}, outside = {0, 0, 65, 1}, empty = {2, 2, 2, 3}, inverted = {3, 1, 1, 3};
  RECT dxt_aligned = {4, 4, 8, 8}, dxt_misaligned = {1, 1, 5, 5}, dxt_edge = {4, 4, 6, 6};
  first = argc > 1 ? atoi(argv[1]) : 0;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  {
    D3DPRESENT_PARAMETERS pp = params(16, 16);
    HRESULT hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
    report("setup", hr);
    if (FAILED(hr)) return 1;
  }
  IDirect3DDevice9_GetDeviceCaps(dev, &caps);

  /* --- caps --- */
  CHECK("caps_max_texture_width", caps.MaxTextureWidth);
  CHECK("caps_max_texture_height", caps.MaxTextureHeight);
  CHECK("caps_texture_caps", caps.TextureCaps);
  CHECK("caps_texture_filter_caps", caps.TextureFilterCaps);
  CHECK("caps_cube_texture_filter_caps", caps.CubeTextureFilterCaps);
  CHECK("caps_texture_address_caps", caps.TextureAddressCaps);
  CHECK("caps_max_texture_aspect_ratio", caps.MaxTextureAspectRatio);
  CHECK("caps_max_texture_repeat", caps.MaxTextureRepeat);
  CHECK("caps_max_anisotropy", caps.MaxAnisotropy);
  CHECK("caps_texture_op_caps", caps.TextureOpCaps);
  CHECK("caps_max_texture_blend_stages", caps.MaxTextureBlendStages);
  CHECK("caps_max_simultaneous_textures", caps.MaxSimultaneousTextures);

  /* --- sizes --- */
  CHECK("tex_ok", tex(64, 64, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_width_0", tex(0, 64, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_height_0", tex(64, 0, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_width_max", tex(caps.MaxTextureWidth, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_width_max_plus_1", tex(caps.MaxTextureWidth + 1, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_height_max_plus_1", tex(1, caps.MaxTextureHeight + 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_width_max_plus_1_scratch", tex(caps.MaxTextureWidth + 1, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH));
  CHECK("tex_width_max_plus_1_systemmem", tex(caps.MaxTextureWidth + 1, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM));
  CHECK("tex_npot_5x3", tex(5, 3, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_npot_5x3_levels_0", levels_of(5, 3, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_npot_5x3_levels_3", levels_of(5, 3, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_npot_5x3_levels_4", levels_of(5, 3, 4, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_64x64_levels_0", levels_of(64, 64, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_64x64_levels_7", levels_of(64, 64, 7, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_64x64_levels_8", levels_of(64, 64, 8, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_64x64_levels_100", levels_of(64, 64, 100, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_64x1_levels_0", levels_of(64, 1, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("tex_1x1_levels_0", levels_of(1, 1, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));

  /* --- formats (managed pool, 8x8, one level) --- */
  CHECK("fmt_a8r8g8b8", tex(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("fmt_x8r8g8b8", tex(8, 8, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED));
  CHECK("fmt_r5g6b5", tex(8, 8, 1, 0, D3DFMT_R5G6B5, D3DPOOL_MANAGED));
  CHECK("fmt_x1r5g5b5", tex(8, 8, 1, 0, D3DFMT_X1R5G5B5, D3DPOOL_MANAGED));
  CHECK("fmt_a1r5g5b5", tex(8, 8, 1, 0, D3DFMT_A1R5G5B5, D3DPOOL_MANAGED));
  CHECK("fmt_a4r4g4b4", tex(8, 8, 1, 0, D3DFMT_A4R4G4B4, D3DPOOL_MANAGED));
  CHECK("fmt_x4r4g4b4", tex(8, 8, 1, 0, D3DFMT_X4R4G4B4, D3DPOOL_MANAGED));
  CHECK("fmt_a8", tex(8, 8, 1, 0, D3DFMT_A8, D3DPOOL_MANAGED));
  CHECK("fmt_l8", tex(8, 8, 1, 0, D3DFMT_L8, D3DPOOL_MANAGED));
  CHECK("fmt_a8l8", tex(8, 8, 1, 0, D3DFMT_A8L8, D3DPOOL_MANAGED));
  CHECK("fmt_l16", tex(8, 8, 1, 0, D3DFMT_L16, D3DPOOL_MANAGED));
  CHECK("fmt_a8b8g8r8", tex(8, 8, 1, 0, D3DFMT_A8B8G8R8, D3DPOOL_MANAGED));
  CHECK("fmt_x8b8g8r8", tex(8, 8, 1, 0, D3DFMT_X8B8G8R8, D3DPOOL_MANAGED));
  CHECK("fmt_dxt1", tex(8, 8, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("fmt_dxt2", tex(8, 8, 1, 0, D3DFMT_DXT2, D3DPOOL_MANAGED));
  CHECK("fmt_dxt3", tex(8, 8, 1, 0, D3DFMT_DXT3, D3DPOOL_MANAGED));
  CHECK("fmt_dxt4", tex(8, 8, 1, 0, D3DFMT_DXT4, D3DPOOL_MANAGED));
  CHECK("fmt_dxt5", tex(8, 8, 1, 0, D3DFMT_DXT5, D3DPOOL_MANAGED));
  CHECK("fmt_v8u8", tex(8, 8, 1, 0, D3DFMT_V8U8, D3DPOOL_MANAGED));
  CHECK("fmt_q8w8v8u8", tex(8, 8, 1, 0, D3DFMT_Q8W8V8U8, D3DPOOL_MANAGED));
  CHECK("fmt_r8g8b8", tex(8, 8, 1, 0, D3DFMT_R8G8B8, D3DPOOL_MANAGED));
  CHECK("fmt_p8", tex(8, 8, 1, 0, D3DFMT_P8, D3DPOOL_MANAGED));
  CHECK("fmt_unknown", tex(8, 8, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED));
  CHECK("fmt_0x12345", tex(8, 8, 1, 0, (D3DFORMAT)0x12345, D3DPOOL_MANAGED));
  CHECK("fmt_index16", tex(8, 8, 1, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED));
  CHECK("fmt_vertexdata", tex(8, 8, 1, 0, D3DFMT_VERTEXDATA, D3DPOOL_MANAGED));
  CHECK("fmt_d24s8_managed", tex(8, 8, 1, 0, D3DFMT_D24S8, D3DPOOL_MANAGED));
  CHECK("fmt_d24s8_default_depthstencil", tex(8, 8, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, D3DPOOL_DEFAULT));
  CHECK("fmt_a8r8g8b8_scratch_any", tex(8, 8, 1, 0, D3DFMT_D24S8, D3DPOOL_SCRATCH));

  /* --- DXT sizes --- */
  CHECK("dxt1_5x5_managed", tex(5, 5, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("dxt1_2x2_managed", tex(2, 2, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("dxt1_1x1_managed", tex(1, 1, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("dxt1_6x4_managed", tex(6, 4, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("dxt5_5x5_managed", tex(5, 5, 1, 0, D3DFMT_DXT5, D3DPOOL_MANAGED));
  CHECK("dxt1_5x5_default", tex(5, 5, 1, 0, D3DFMT_DXT1, D3DPOOL_DEFAULT));
  CHECK("dxt1_5x5_systemmem", tex(5, 5, 1, 0, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM));
  CHECK("dxt1_5x5_scratch", tex(5, 5, 1, 0, D3DFMT_DXT1, D3DPOOL_SCRATCH));
  CHECK("dxt1_16x16_levels_0", levels_of(16, 16, 0, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("dxt1_12x8_levels_0", levels_of(12, 8, 0, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("dxt1_16x16_pitch_0", pitch_of(16, 16, 0, D3DFMT_DXT1));
  CHECK("dxt1_16x16_pitch_2", pitch_of(16, 16, 2, D3DFMT_DXT1));
  CHECK("dxt1_16x16_pitch_4", pitch_of(16, 16, 4, D3DFMT_DXT1));
  CHECK("dxt5_16x16_pitch_0", pitch_of(16, 16, 0, D3DFMT_DXT5));
  CHECK("dxt5_16x16_pitch_3", pitch_of(16, 16, 3, D3DFMT_DXT5));
  CHECK("dxt3_12x8_pitch_0", pitch_of(12, 8, 0, D3DFMT_DXT3));

  /* --- pitches of uncompressed levels --- */
  CHECK("pitch_a8r8g8b8_5", pitch_of(5, 3, 0, D3DFMT_A8R8G8B8));
  CHECK("pitch_a8r8g8b8_5_level_1", pitch_of(5, 3, 1, D3DFMT_A8R8G8B8));
  CHECK("pitch_r5g6b5_5", pitch_of(5, 3, 0, D3DFMT_R5G6B5));
  CHECK("pitch_r5g6b5_5_level_1", pitch_of(5, 3, 1, D3DFMT_R5G6B5));
  CHECK("pitch_a8_5", pitch_of(5, 3, 0, D3DFMT_A8));
  CHECK("pitch_l8_5", pitch_of(5, 3, 0, D3DFMT_L8));
  CHECK("pitch_l8_1", pitch_of(1, 1, 0, D3DFMT_L8));
  CHECK("pitch_a8l8_3", pitch_of(3, 3, 0, D3DFMT_A8L8));
  CHECK("pitch_v8u8_3", pitch_of(3, 3, 0, D3DFMT_V8U8));
  CHECK("pitch_l8_64", pitch_of(64, 4, 0, D3DFMT_L8));

  /* --- pools and usages --- */
  CHECK("pool_default", tex(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("pool_systemmem", tex(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM));
  CHECK("pool_scratch", tex(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH));
  CHECK("pool_7", tex(8, 8, 1, 0, D3DFMT_A8R8G8B8, (D3DPOOL)7));
  CHECK("usage_rendertarget_default", tex(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("usage_rendertarget_managed", tex(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("usage_rendertarget_systemmem", tex(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM));
  CHECK("usage_rendertarget_scratch", tex(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH));
  CHECK("usage_rendertarget_dxt1", tex(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_DXT1, D3DPOOL_DEFAULT));
  CHECK("usage_dynamic_default", tex(8, 8, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("usage_dynamic_managed", tex(8, 8, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("usage_dynamic_systemmem", tex(8, 8, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM));
  CHECK("usage_dynamic_scratch", tex(8, 8, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH));
  CHECK("usage_dynamic_rendertarget", tex(8, 8, 1, D3DUSAGE_DYNAMIC | D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("usage_writeonly", tex(8, 8, 1, D3DUSAGE_WRITEONLY, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("usage_0x80000000", tex(8, 8, 1, 0x80000000u, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("usage_depthstencil_a8r8g8b8", tex(8, 8, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("autogen_managed_levels_0", levels_of(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("autogen_managed_levels_1", levels_of(64, 64, 1, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("autogen_managed_levels_2", levels_of(64, 64, 2, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("autogen_default_levels_0", levels_of(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("autogen_systemmem", levels_of(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM));
  CHECK("autogen_scratch", levels_of(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH));
  CHECK("autogen_dxt1", levels_of(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("autogen_dynamic_default", levels_of(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP | D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));

  /* --- level descriptions, locks --- */
  t = make(5, 3, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
  CHECK("desc_level_0", IDirect3DTexture9_GetLevelDesc(t, 0, &desc));
  CHECK("desc_level_0_width", desc.Width);
  CHECK("desc_level_0_height", desc.Height);
  CHECK("desc_level_0_type", desc.Type);
  CHECK("desc_level_0_pool", desc.Pool);
  CHECK("desc_level_0_format", desc.Format);
  CHECK("desc_level_0_usage", desc.Usage);
  CHECK("desc_level_1", IDirect3DTexture9_GetLevelDesc(t, 1, &desc));
  CHECK("desc_level_1_width", desc.Width);
  CHECK("desc_level_1_height", desc.Height);
  CHECK("desc_level_2", IDirect3DTexture9_GetLevelDesc(t, 2, &desc));
  CHECK("desc_level_2_width", desc.Width);
  CHECK("desc_level_2_height", desc.Height);
  CHECK("desc_level_3", IDirect3DTexture9_GetLevelDesc(t, 3, &desc));
  s = NULL;
  CHECK("surface_level_3", IDirect3DTexture9_GetSurfaceLevel(t, 3, &s));
  CHECK("lock_level_3", lock_hr(t, 3, NULL, 0));
  CHECK("unlock_level_3", IDirect3DTexture9_UnlockRect(t, 3));
  CHECK("unlock_not_locked", IDirect3DTexture9_UnlockRect(t, 0));
  CHECK("lock_level_0", lock_hr(t, 0, NULL, 0));
  CHECK("lock_level_0_again", lock_hr(t, 0, NULL, 0));
  CHECK("lock_level_1_while_0_locked", lock_hr(t, 1, NULL, 0));
  CHECK("unlock_level_1", IDirect3DTexture9_UnlockRect(t, 1));
  CHECK("unlock_level_0", IDirect3DTexture9_UnlockRect(t, 0));
  CHECK("unlock_level_0_again", IDirect3DTexture9_UnlockRect(t, 0));
  CHECK("lock_rect_inside", lock_hr(t, 0, &inside, 0));
  CHECK("unlock_rect_inside", IDirect3DTexture9_UnlockRect(t, 0));
  CHECK("lock_rect_outside", lock_hr(t, 0, &outside, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("lock_rect_empty", lock_hr(t, 0, &empty, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("lock_rect_inverted", lock_hr(t, 0, &inverted, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("lock_readonly", lock_hr(t, 0, NULL, D3DLOCK_READONLY));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("lock_discard_managed", lock_hr(t, 0, NULL, D3DLOCK_DISCARD));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("lock_flags_0xffffffff", lock_hr(t, 0, NULL, 0xffffffffu));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("add_dirty_rect_null", IDirect3DTexture9_AddDirtyRect(t, NULL));
  CHECK("add_dirty_rect_outside", IDirect3DTexture9_AddDirtyRect(t, &outside));
  CHECK("get_type", IDirect3DTexture9_GetType(t));
  CHECK("lod_initial", IDirect3DTexture9_GetLOD(t));
  CHECK("set_lod_1_returns", IDirect3DTexture9_SetLOD(t, 1));
  CHECK("lod_after_1", IDirect3DTexture9_GetLOD(t));
  CHECK("set_lod_100_returns", IDirect3DTexture9_SetLOD(t, 100));
  CHECK("lod_after_100", IDirect3DTexture9_GetLOD(t));
  CHECK("priority_initial", IDirect3DTexture9_GetPriority(t));
  CHECK("set_priority_5_returns", IDirect3DTexture9_SetPriority(t, 5));
  CHECK("priority_after_5", IDirect3DTexture9_GetPriority(t));
  CHECK("autogen_filter_initial", IDirect3DTexture9_GetAutoGenFilterType(t));
  CHECK("set_autogen_filter_point_plain", IDirect3DTexture9_SetAutoGenFilterType(t, D3DTEXF_POINT));
  /* references: surfaces of a texture count on their container */
  CHECK("refs_initial", refs((IUnknown *)t));
  s = NULL;
  CHECK("surface_level_1", IDirect3DTexture9_GetSurfaceLevel(t, 1, &s));
  CHECK("refs_with_surface", refs((IUnknown *)t));
  CHECK("surface_refs", refs((IUnknown *)s));
  s2 = NULL;
  IDirect3DTexture9_GetSurfaceLevel(t, 1, &s2);
  CHECK("surface_same_object", s == s2);
  CHECK("refs_with_two_surfaces", refs((IUnknown *)t));
  CHECK("surface_desc", IDirect3DSurface9_GetDesc(s, &desc));
  CHECK("surface_desc_width", desc.Width);
  CHECK("surface_desc_type", desc.Type);
  CHECK("surface_desc_usage", desc.Usage);
  CHECK("surface_lock", IDirect3DSurface9_LockRect(s, &lr, NULL, 0));
  CHECK("texture_lock_while_surface_locked", lock_hr(t, 1, NULL, 0));
  CHECK("texture_unlock_surface_lock", IDirect3DTexture9_UnlockRect(t, 1));
  CHECK("surface_unlock_after_texture_unlock", IDirect3DSurface9_UnlockRect(s));
  CHECK("surface_release_1", IDirect3DSurface9_Release(s2));
  CHECK("surface_release_2", IDirect3DSurface9_Release(s));
  CHECK("refs_after_surfaces", refs((IUnknown *)t));
  CHECK("texture_release", IDirect3DTexture9_Release(t));

  /* --- non-managed textures: LOD, priority, locks --- */
  t = make(8, 8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("default_lock", lock_hr(t, 0, NULL, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("default_set_lod_returns", IDirect3DTexture9_SetLOD(t, 2));
  CHECK("default_lod_after", IDirect3DTexture9_GetLOD(t));
  CHECK("default_set_priority_returns", IDirect3DTexture9_SetPriority(t, 5));
  CHECK("default_priority_after", IDirect3DTexture9_GetPriority(t));
  IDirect3DTexture9_Release(t);
  t = make(8, 8, 0, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("dynamic_lock", lock_hr(t, 0, NULL, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("dynamic_lock_discard", lock_hr(t, 0, NULL, D3DLOCK_DISCARD));
  IDirect3DTexture9_UnlockRect(t, 0);
  IDirect3DTexture9_Release(t);
  t = make(8, 8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
  CHECK("systemmem_lock", lock_hr(t, 0, NULL, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("systemmem_set_lod_returns", IDirect3DTexture9_SetLOD(t, 2));
  CHECK("systemmem_lod_after", IDirect3DTexture9_GetLOD(t));
  IDirect3DTexture9_Release(t);
  t = make(8, 8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
  CHECK("scratch_lock", lock_hr(t, 0, NULL, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("scratch_set_texture", IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)t));
  IDirect3DDevice9_SetTexture(dev, 0, NULL);
  IDirect3DTexture9_Release(t);
  t = make(8, 8, 0, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
  CHECK("rendertarget_lock", lock_hr(t, 0, NULL, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  IDirect3DTexture9_Release(t);
  t = make(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
  CHECK("autogen_lock_level_0", lock_hr(t, 0, NULL, 0));
  IDirect3DTexture9_UnlockRect(t, 0);
  CHECK("autogen_lock_level_1", lock_hr(t, 1, NULL, 0));
  IDirect3DTexture9_UnlockRect(t, 1);
  CHECK("autogen_desc_level_1", IDirect3DTexture9_GetLevelDesc(t, 1, &desc));
  CHECK("autogen_surface_level_1", IDirect3DTexture9_GetSurfaceLevel(t, 1, &s));
  CHECK("autogen_filter_initial_autogen", IDirect3DTexture9_GetAutoGenFilterType(t));
  CHECK("autogen_set_filter_point", IDirect3DTexture9_SetAutoGenFilterType(t, D3DTEXF_POINT));
  CHECK("autogen_filter_after_point", IDirect3DTexture9_GetAutoGenFilterType(t));
  CHECK("autogen_set_filter_none", IDirect3DTexture9_SetAutoGenFilterType(t, D3DTEXF_NONE));
  CHECK("autogen_set_filter_anisotropic", IDirect3DTexture9_SetAutoGenFilterType(t, D3DTEXF_ANISOTROPIC));
  CHECK("autogen_set_lod_1_returns", IDirect3DTexture9_SetLOD(t, 1));
  CHECK("autogen_lod_after_1", IDirect3DTexture9_GetLOD(t));
  IDirect3DTexture9_Release(t);

  /* --- DXT rectangles --- */
  CHECK("dxt1_rect_aligned_offset", rect_offset(16, 16, D3DFMT_DXT1, D3DPOOL_MANAGED, 0, 4, 4, 8, 8));
  CHECK("dxt1_rect_misaligned_managed", rect_offset(16, 16, D3DFMT_DXT1, D3DPOOL_MANAGED, 0, 1, 1, 5, 5));
  CHECK("dxt1_rect_misaligned_systemmem", rect_offset(16, 16, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM, 0, 1, 1, 5, 5));
  CHECK("dxt1_rect_misaligned_scratch", rect_offset(16, 16, D3DFMT_DXT1, D3DPOOL_SCRATCH, 0, 1, 1, 5, 5));
  CHECK("dxt1_rect_misaligned_dynamic", rect_offset(16, 16, D3DFMT_DXT1, D3DPOOL_DEFAULT, D3DUSAGE_DYNAMIC, 1, 1, 5, 5));
  CHECK("dxt1_rect_partial_block", rect_offset(16, 16, D3DFMT_DXT1, D3DPOOL_MANAGED, 0, 4, 4, 6, 6));
  CHECK("dxt1_rect_edge_5x5", rect_offset(5, 5, D3DFMT_DXT1, D3DPOOL_MANAGED, 0, 4, 4, 5, 5));
  CHECK("dxt5_rect_aligned_offset", rect_offset(16, 16, D3DFMT_DXT5, D3DPOOL_MANAGED, 0, 8, 4, 12, 8));
  CHECK("a8r8g8b8_rect_offset", rect_offset(16, 16, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, 0, 3, 2, 5, 4));
  CHECK("r5g6b5_rect_offset", rect_offset(16, 16, D3DFMT_R5G6B5, D3DPOOL_MANAGED, 0, 3, 2, 5, 4));
  (void)dxt_aligned; (void)dxt_misaligned; (void)dxt_edge;

  /* --- cube textures --- */
  CHECK("cube_ok", cube(16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_edge_0", cube(0, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_edge_max_plus_1", cube(caps.MaxTextureWidth + 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_npot_5", cube(5, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_16_levels_0", cube_levels(16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_16_levels_6", cube_levels(16, 6, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_5_levels_0", cube_levels(5, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_dxt1_16", cube(16, 0, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
  CHECK("cube_unknown_format", cube(16, 0, 0, (D3DFORMAT)0x12345, D3DPOOL_MANAGED));
  CHECK("cube_rendertarget_managed", cube(16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_rendertarget_default", cube(16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT));
  CHECK("cube_dynamic_managed", cube(16, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_autogen_levels", cube_levels(16, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("cube_pool_scratch", cube(16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH));
  CHECK("cube_pool_systemmem", cube(16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM));
  c = NULL;
  IDirect3DDevice9_CreateCubeTexture(dev, 8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &c, NULL);
  CHECK("cube_get_type", IDirect3DCubeTexture9_GetType(c));
  CHECK("cube_lock_face_5", IDirect3DCubeTexture9_LockRect(c, D3DCUBEMAP_FACE_NEGATIVE_Z, 0, &lr, NULL, 0));
  CHECK("cube_lock_face_5_pitch", lr.Pitch);
  CHECK("cube_lock_face_0_while_5_locked", IDirect3DCubeTexture9_LockRect(c, D3DCUBEMAP_FACE_POSITIVE_X, 0, &lr, NULL, 0));
  CHECK("cube_lock_face_5_again", IDirect3DCubeTexture9_LockRect(c, D3DCUBEMAP_FACE_NEGATIVE_Z, 0, &lr, NULL, 0));
  CHECK("cube_unlock_face_0", IDirect3DCubeTexture9_UnlockRect(c, D3DCUBEMAP_FACE_POSITIVE_X, 0));
  CHECK("cube_unlock_face_5", IDirect3DCubeTexture9_UnlockRect(c, D3DCUBEMAP_FACE_NEGATIVE_Z, 0));
  CHECK("cube_unlock_face_5_again", IDirect3DCubeTexture9_UnlockRect(c, D3DCUBEMAP_FACE_NEGATIVE_Z, 0));
  CHECK("cube_lock_face_6", IDirect3DCubeTexture9_LockRect(c, (D3DCUBEMAP_FACES)6, 0, &lr, NULL, 0));
  CHECK("cube_unlock_face_6", IDirect3DCubeTexture9_UnlockRect(c, (D3DCUBEMAP_FACES)6, 0));
  CHECK("cube_lock_level_4", IDirect3DCubeTexture9_LockRect(c, D3DCUBEMAP_FACE_POSITIVE_X, 4, &lr, NULL, 0));
  s = NULL;
  CHECK("cube_surface_face_6", IDirect3DCubeTexture9_GetCubeMapSurface(c, (D3DCUBEMAP_FACES)6, 0, &s));
  CHECK("cube_surface_level_4", IDirect3DCubeTexture9_GetCubeMapSurface(c, D3DCUBEMAP_FACE_POSITIVE_X, 4, &s));
  CHECK("cube_desc_level_3", IDirect3DCubeTexture9_GetLevelDesc(c, 3, &desc));
  CHECK("cube_desc_level_3_width", desc.Width);
  CHECK("cube_desc_level_3_type", desc.Type);
  CHECK("cube_desc_level_4", IDirect3DCubeTexture9_GetLevelDesc(c, 4, &desc));
  CHECK("cube_add_dirty_rect_face_6", IDirect3DCubeTexture9_AddDirtyRect(c, (D3DCUBEMAP_FACES)6, NULL));
  CHECK("cube_add_dirty_rect_null", IDirect3DCubeTexture9_AddDirtyRect(c, D3DCUBEMAP_FACE_POSITIVE_Y, NULL));
  CHECK("cube_surface_face_2", IDirect3DCubeTexture9_GetCubeMapSurface(c, D3DCUBEMAP_FACE_POSITIVE_Y, 1, &s));
  CHECK("cube_refs_with_surface", refs((IUnknown *)c));
  IDirect3DSurface9_Release(s);
  CHECK("cube_release", IDirect3DCubeTexture9_Release(c));

  /* --- what texels read in the cascade (stage 0 SELECTARG1 TEXTURE; centre pixel X8R8G8B8) --- */
  CHECK("read_v8u8_texture", sampled(D3DFMT_V8U8, 0xc040, D3DTOP_SELECTARG1, D3DTA_TEXTURE));
  CHECK("read_v8u8_texture_negative", sampled(D3DFMT_V8U8, 0x80ff, D3DTOP_SELECTARG1, D3DTA_TEXTURE));
  CHECK("read_v8u8_alpha", sampled(D3DFMT_V8U8, 0xc040, D3DTOP_SELECTARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE));
  CHECK("read_q8w8v8u8_texture", sampled(D3DFMT_Q8W8V8U8, 0x7f40c020, D3DTOP_SELECTARG1, D3DTA_TEXTURE));
  CHECK("read_a8_texture", sampled(D3DFMT_A8, 0x80, D3DTOP_SELECTARG1, D3DTA_TEXTURE));
  CHECK("read_a8_alpha", sampled(D3DFMT_A8, 0x80, D3DTOP_SELECTARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE));
  CHECK("read_l8_texture", sampled(D3DFMT_L8, 0x80, D3DTOP_SELECTARG1, D3DTA_TEXTURE));
  CHECK("read_l8_alpha", sampled(D3DFMT_L8, 0x80, D3DTOP_SELECTARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE));
  CHECK("read_x8r8g8b8_alpha", sampled(D3DFMT_X8R8G8B8, 0x00102030, D3DTOP_SELECTARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE));
  CHECK("read_r5g6b5_texture", sampled(D3DFMT_R5G6B5, 0x8410, D3DTOP_SELECTARG1, D3DTA_TEXTURE));
  CHECK("read_a4r4g4b4_texture", sampled(D3DFMT_A4R4G4B4, 0x8421, D3DTOP_SELECTARG1, D3DTA_TEXTURE));
  CHECK("read_a8l8_alpha", sampled(D3DFMT_A8L8, 0x4080, D3DTOP_SELECTARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE));

  IDirect3DDevice9_Release(dev);
  IDirect3D9_Release(d3d);
  return 0;
}
