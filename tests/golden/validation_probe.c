/* Bad-input probe for a real Direct3D 9: makes the invalid (and some borderline valid) calls that
 * tests/test_validation.py checks and prints "<check> <HRESULT>" for each. Built and run by
 * tests/golden/probe_validation.py; its output is tests/golden/validation_probe.hr.
 * A check that crashes the runtime ends the output; the driver reruns from the next one (argv[1]). */
#include <windows.h>
#include <d3d9.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;
static HWND window;
static int first, index;

static void report(const char *name, HRESULT hr) {
  printf("%s %08lx\n", name, (unsigned long)hr);
  fflush(stdout);
}

/* Runs a check only from index `first` on, so that a crash can be skipped by rerunning. */
#define CHECK(name, expr) do { if (index++ >= first) report(name, (expr)); } while (0)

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

static HRESULT create_device(UINT w, UINT h, HWND focus) {
  D3DPRESENT_PARAMETERS pp = params(w, h);
  IDirect3DDevice9 *d = NULL;
  pp.hDeviceWindow = focus;
  HRESULT hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, focus, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &d);
  if (SUCCEEDED(hr)) IDirect3DDevice9_Release(d);
  return hr;
}

static HRESULT create_vb(UINT length, DWORD fvf, D3DPOOL pool) {
  IDirect3DVertexBuffer9 *vb = NULL;
  HRESULT hr = IDirect3DDevice9_CreateVertexBuffer(dev, length, 0, fvf, pool, &vb, NULL);
  if (SUCCEEDED(hr)) IDirect3DVertexBuffer9_Release(vb);
  return hr;
}

static HRESULT create_ib(UINT length, D3DFORMAT format, D3DPOOL pool) {
  IDirect3DIndexBuffer9 *ib = NULL;
  HRESULT hr = IDirect3DDevice9_CreateIndexBuffer(dev, length, 0, format, pool, &ib, NULL);
  if (SUCCEEDED(hr)) IDirect3DIndexBuffer9_Release(ib);
  return hr;
}

static HRESULT lock_vb(IDirect3DVertexBuffer9 *vb, UINT offset, UINT size) {
  void *p = NULL;
  HRESULT hr = IDirect3DVertexBuffer9_Lock(vb, offset, size, &p, 0);
  if (SUCCEEDED(hr)) IDirect3DVertexBuffer9_Unlock(vb);
  return hr;
}

static HRESULT lock_ib(IDirect3DIndexBuffer9 *ib, UINT offset, UINT size) {
  void *p = NULL;
  HRESULT hr = IDirect3DIndexBuffer9_Lock(ib, offset, size, &p, 0);
  if (SUCCEEDED(hr)) IDirect3DIndexBuffer9_Unlock(ib);
  return hr;
}

static HRESULT viewport(DWORD x, DWORD y, DWORD w, DWORD h, float minz, float maxz) {
  D3DVIEWPORT9 vp = {x, y, w, h, minz, maxz};
  return IDirect3DDevice9_SetViewport(dev, &vp);
}

static HRESULT surface(UINT w, UINT h) {
  IDirect3DSurface9 *s = NULL;
  HRESULT hr = IDirect3DDevice9_CreateOffscreenPlainSurface(dev, w, h, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &s, NULL);
  if (SUCCEEDED(hr)) IDirect3DSurface9_Release(s);
  return hr;
}

/* An FNV-1a hash of the 64x64 render target's RGB: equal images give equal hashes. Ends the scene to read
 * back, then clears to black and begins a new one. */
static DWORD image_hash(void) {
  IDirect3DSurface9 *rt = NULL, *copy = NULL;
  D3DLOCKED_RECT lr;
  DWORD hash = 2166136261u;
  int x, y;
  IDirect3DDevice9_EndScene(dev);
  IDirect3DDevice9_GetRenderTarget(dev, 0, &rt);
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 64, 64, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &copy, NULL);
  if (rt && copy && SUCCEEDED(IDirect3DDevice9_GetRenderTargetData(dev, rt, copy))
      && SUCCEEDED(IDirect3DSurface9_LockRect(copy, &lr, NULL, D3DLOCK_READONLY))) {
    for (y = 0; y < 64; ++y)
      for (x = 0; x < 64; ++x) {
        hash ^= ((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x] & 0x00ffffff;
        hash *= 16777619u;
      }
    IDirect3DSurface9_UnlockRect(copy);
  }
  if (copy) IDirect3DSurface9_Release(copy);
  if (rt) IDirect3DSurface9_Release(rt);
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
  IDirect3DDevice9_BeginScene(dev);
  return hash;
}

/* D3D_OK when the image drawn since the last hash equals `expected` and differs from an empty one. */
static HRESULT renders(DWORD expected, DWORD empty) {
  DWORD got = image_hash();
  return got == expected && got != empty ? D3D_OK : E_FAIL;
}

/* D3D_OK when nothing was drawn since the last hash. */
static HRESULT renders_nothing(DWORD empty) {
  return image_hash() == empty ? D3D_OK : E_FAIL;
}

static IDirect3DVertexBuffer9 *bound_stream(void) {
  IDirect3DVertexBuffer9 *vb = NULL;
  UINT offset, stride;
  IDirect3DDevice9_GetStreamSource(dev, 0, &vb, &offset, &stride);
  if (vb) IDirect3DVertexBuffer9_Release(vb);
  return vb;
}

static IDirect3DIndexBuffer9 *bound_indices(void) {
  IDirect3DIndexBuffer9 *ib = NULL;
  IDirect3DDevice9_GetIndices(dev, &ib);
  if (ib) IDirect3DIndexBuffer9_Release(ib);
  return ib;
}

static DWORD fvf_now(void) {
  DWORD fvf = 0xdeadbeef;
  IDirect3DDevice9_GetFVF(dev, &fvf);
  return fvf;
}

static void set_indices(IDirect3DIndexBuffer9 *ib, const WORD *indices) {
  void *p;
  IDirect3DIndexBuffer9_Lock(ib, 0, 0, &p, 0);
  memcpy(p, indices, 6 * sizeof(WORD));
  IDirect3DIndexBuffer9_Unlock(ib);
}

/* Four vertices XYZ|NORMAL (24 bytes), a screen-filling quad. */
static const float quad[4][6] = {
  {-1, -1, 0.5f, 0, 0, -1}, {-1, 1, 0.5f, 0, 0, -1}, {1, -1, 0.5f, 0, 0, -1}, {1, 1, 0.5f, 0, 0, -1}};

/* DrawPrimitiveUP (or DrawPrimitive, stream 0 unset) of `count` primitives on a new device that never had
 * SetFVF. */
static HRESULT fresh_device_draw(UINT count, BOOL up) {
  D3DPRESENT_PARAMETERS pp = params(64, 64);
  IDirect3DDevice9 *d = NULL;
  HRESULT hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &d);
  if (FAILED(hr)) return hr;
  IDirect3DDevice9_BeginScene(d);
  hr = up ? IDirect3DDevice9_DrawPrimitiveUP(d, D3DPT_TRIANGLESTRIP, count, quad, 24)
          : IDirect3DDevice9_DrawPrimitive(d, D3DPT_TRIANGLESTRIP, 0, count);
  IDirect3DDevice9_EndScene(d);
  IDirect3DDevice9_Release(d);
  return hr;
}

/* The quad twice: eight vertices, the second four a copy of the first. */
static const float quad8[8][6] = {
  {-1, -1, 0.5f, 0, 0, -1}, {-1, 1, 0.5f, 0, 0, -1}, {1, -1, 0.5f, 0, 0, -1}, {1, 1, 0.5f, 0, 0, -1},
  {-1, -1, 0.5f, 0, 0, -1}, {-1, 1, 0.5f, 0, 0, -1}, {1, -1, 0.5f, 0, 0, -1}, {1, 1, 0.5f, 0, 0, -1}};

/* --- issue 12 helpers: texture stages, samplers, textures --- */
static HRESULT set_tss(DWORD stage, DWORD type, DWORD value) {
  return IDirect3DDevice9_SetTextureStageState(dev, stage, (D3DTEXTURESTAGESTATETYPE)type, value);
}

static HRESULT get_tss_hr(DWORD stage, DWORD type) {
  DWORD v = 0xdeadbeef;
  return IDirect3DDevice9_GetTextureStageState(dev, stage, (D3DTEXTURESTAGESTATETYPE)type, &v);
}

/* The value GetTextureStageState writes (0xdeadbeef where it writes none), printed as the check's value. */
static DWORD get_tss_value(DWORD stage, DWORD type) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetTextureStageState(dev, stage, (D3DTEXTURESTAGESTATETYPE)type, &v);
  return v;
}

static HRESULT set_samp(DWORD sampler, DWORD type, DWORD value) {
  return IDirect3DDevice9_SetSamplerState(dev, sampler, (D3DSAMPLERSTATETYPE)type, value);
}

static HRESULT get_samp_hr(DWORD sampler, DWORD type) {
  DWORD v = 0xdeadbeef;
  return IDirect3DDevice9_GetSamplerState(dev, sampler, (D3DSAMPLERSTATETYPE)type, &v);
}

static DWORD get_samp_value(DWORD sampler, DWORD type) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetSamplerState(dev, sampler, (D3DSAMPLERSTATETYPE)type, &v);
  return v;
}

static HRESULT get_tex_hr(DWORD stage) {
  IDirect3DBaseTexture9 *t = (IDirect3DBaseTexture9 *)0x1;
  HRESULT hr = IDirect3DDevice9_GetTexture(dev, stage, &t);
  if (SUCCEEDED(hr) && t && t != (IDirect3DBaseTexture9 *)0x1) IDirect3DBaseTexture9_Release(t);
  return hr;
}

/* What GetTexture writes: 0 for NULL, 1 for `expected`, 2 for another texture, 0xdeadbeef for nothing. */
static DWORD get_tex_is(DWORD stage, IDirect3DBaseTexture9 *expected) {
  IDirect3DBaseTexture9 *t = (IDirect3DBaseTexture9 *)0x1;
  IDirect3DDevice9_GetTexture(dev, stage, &t);
  if (t == (IDirect3DBaseTexture9 *)0x1) return 0xdeadbeef;
  if (!t) return 0;
  IDirect3DBaseTexture9_Release(t);
  return t == expected ? 1 : 2;
}

static HRESULT create_tex(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool) {
  IDirect3DTexture9 *t = NULL;
  HRESULT hr = IDirect3DDevice9_CreateTexture(dev, w, h, levels, usage, format, pool, &t, NULL);
  if (SUCCEEDED(hr)) IDirect3DTexture9_Release(t);
  return hr;
}

static DWORD tex_levels(UINT w, UINT h, UINT levels) {
  IDirect3DTexture9 *t = NULL;
  DWORD n;
  if (FAILED(IDirect3DDevice9_CreateTexture(dev, w, h, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, NULL)))
    return 0xdeadbeef;
  n = IDirect3DTexture9_GetLevelCount(t);
  IDirect3DTexture9_Release(t);
  return n;
}

static HRESULT lock_level(IDirect3DTexture9 *t, UINT level) {
  D3DLOCKED_RECT lr;
  HRESULT hr = IDirect3DTexture9_LockRect(t, level, &lr, NULL, 0);
  if (SUCCEEDED(hr)) IDirect3DTexture9_UnlockRect(t, level);
  return hr;
}

static HRESULT set_xform(DWORD state) {
  D3DMATRIX m;
  memset(&m, 0, sizeof(m));
  m._11 = m._22 = m._33 = m._44 = 1.0f;
  return IDirect3DDevice9_SetTransform(dev, (D3DTRANSFORMSTATETYPE)state, &m);
}

static HRESULT get_xform(DWORD state) {
  D3DMATRIX m;
  return IDirect3DDevice9_GetTransform(dev, (D3DTRANSFORMSTATETYPE)state, &m);
}

static DWORD render_state(D3DRENDERSTATETYPE state) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetRenderState(dev, state, &v);
  return v;
}

int main(int argc, char **argv) {
  WNDCLASSA wc;
  IDirect3DVertexBuffer9 *vb = NULL;
  IDirect3DIndexBuffer9 *ib = NULL;
  void *p;
  WORD ok_indices[6] = {0, 1, 2, 2, 1, 3}, far_indices[6] = {0, 1, 7, 2, 1, 3};
  WORD shifted_indices[6] = {1, 2, 3, 3, 2, 4}, high_indices[6] = {4, 5, 6, 6, 5, 7};
  DWORD rs, empty, quad_image;
  first = argc > 1 ? atoi(argv[1]) : 0;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  {
    D3DPRESENT_PARAMETERS pp = params(64, 64);
    HRESULT hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
    report("setup", hr);
    if (FAILED(hr)) return 1;
  }

  /* --- device and surface sizes --- */
  CHECK("create_device_0x0_with_window", create_device(0, 0, window));
  CHECK("create_device_0x0_without_window", create_device(0, 0, NULL));
  CHECK("create_device_16384", create_device(16384, 16, window));
  CHECK("create_device_16385", create_device(16385, 16, window));
  CHECK("create_device_100000", create_device(100000, 16, window));
  CHECK("surface_0_wide", surface(0, 16));
  CHECK("surface_16385_wide", surface(16385, 16));

  /* --- buffer creation --- */
  CHECK("vb_length_0", create_vb(0, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_MANAGED));
  CHECK("vb_length_below_fvf", create_vb(10, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_MANAGED));
  CHECK("vb_length_no_fvf_10", create_vb(10, 0, D3DPOOL_MANAGED));
  CHECK("vb_pool_7", create_vb(96, D3DFVF_XYZ | D3DFVF_NORMAL, (D3DPOOL)7));
  CHECK("vb_pool_scratch", create_vb(96, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_SCRATCH));
  CHECK("vb_fvf_invalid", create_vb(96, 0x3, D3DPOOL_MANAGED));
  CHECK("vb_length_huge", create_vb(0xFFFFFFF0u, 0, D3DPOOL_SYSTEMMEM));
  CHECK("ib_length_0", create_ib(0, D3DFMT_INDEX16, D3DPOOL_MANAGED));
  CHECK("ib_format_a8r8g8b8", create_ib(12, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
  CHECK("ib_pool_7", create_ib(12, D3DFMT_INDEX16, (D3DPOOL)7));
  CHECK("ib_length_odd", create_ib(11, D3DFMT_INDEX16, D3DPOOL_MANAGED));

  /* --- locks on a 96-byte vertex buffer and a 12-byte index buffer --- */
  IDirect3DDevice9_CreateVertexBuffer(dev, 96, 0, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_MANAGED, &vb, NULL);
  IDirect3DDevice9_CreateIndexBuffer(dev, 12, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib, NULL);
  IDirect3DVertexBuffer9_Lock(vb, 0, 0, &p, 0);
  memcpy(p, quad, sizeof(quad));
  IDirect3DVertexBuffer9_Unlock(vb);
  IDirect3DIndexBuffer9_Lock(ib, 0, 0, &p, 0);
  memcpy(p, ok_indices, sizeof(ok_indices));
  IDirect3DIndexBuffer9_Unlock(ib);
  CHECK("vb_lock_whole", lock_vb(vb, 0, 0));
  CHECK("vb_lock_offset_at_end", lock_vb(vb, 96, 0));
  CHECK("vb_lock_offset_beyond_end", lock_vb(vb, 97, 0));
  CHECK("vb_lock_range_beyond_end", lock_vb(vb, 80, 32));
  CHECK("vb_lock_size_beyond_end", lock_vb(vb, 0, 97));
  CHECK("vb_lock_offset_wraps", lock_vb(vb, 0xFFFFFFF0u, 32));
  CHECK("vb_unlock_not_locked", IDirect3DVertexBuffer9_Unlock(vb));
  CHECK("vb_lock_twice_first", IDirect3DVertexBuffer9_Lock(vb, 0, 0, &p, 0));
  CHECK("vb_lock_twice_second", IDirect3DVertexBuffer9_Lock(vb, 0, 0, &p, 0));
  CHECK("vb_unlock_twice_first", IDirect3DVertexBuffer9_Unlock(vb));
  CHECK("vb_unlock_twice_second", IDirect3DVertexBuffer9_Unlock(vb));
  CHECK("ib_lock_offset_beyond_end", lock_ib(ib, 13, 0));
  CHECK("ib_lock_range_beyond_end", lock_ib(ib, 8, 8));
  CHECK("ib_lock_odd_offset", lock_ib(ib, 1, 2));

  /* --- draws inside a scene --- */
  CHECK("begin_scene", IDirect3DDevice9_BeginScene(dev));
  CHECK("begin_scene_twice", IDirect3DDevice9_BeginScene(dev));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  CHECK("set_fvf_0", IDirect3DDevice9_SetFVF(dev, 0));
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 24);
  CHECK("dp_fvf_0", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 1));
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL);
  CHECK("dp_ok", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 1));
  CHECK("dp_count_0", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0));
  CHECK("dp_count_beyond_vb", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 2));
  CHECK("dp_start_beyond_vb", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 2, 1));
  CHECK("dp_start_far_beyond_vb", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 1000000, 1));
  CHECK("ss_stride_0", IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 0));
  CHECK("dp_stride_0", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 1));
  CHECK("ss_stride_12", IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 12));
  CHECK("dp_stride_below_fvf", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 1));
  CHECK("ss_offset_beyond_vb", IDirect3DDevice9_SetStreamSource(dev, 0, vb, 200, 24));
  CHECK("ss_offset_unaligned", IDirect3DDevice9_SetStreamSource(dev, 0, vb, 2, 24));
  CHECK("ss_stream_16", IDirect3DDevice9_SetStreamSource(dev, 16, vb, 0, 24));
  CHECK("ss_null", IDirect3DDevice9_SetStreamSource(dev, 0, NULL, 0, 24));
  CHECK("dp_no_stream", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 1));
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 24);
  CHECK("dip_no_indices", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2));
  IDirect3DDevice9_SetIndices(dev, ib);
  CHECK("dip_ok", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2));
  CHECK("dip_count_beyond_ib", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 3));
  CHECK("dip_start_index_beyond_ib", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 4, 1));
  CHECK("dip_numvertices_0", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 0, 0, 2));
  CHECK("dip_numvertices_beyond_vb", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 40, 0, 2));
  CHECK("dip_base_beyond_vb", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 10, 0, 4, 0, 2));
  CHECK("dip_base_negative", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, -1, 1, 3, 0, 2));
  IDirect3DIndexBuffer9_Lock(ib, 0, 0, &p, 0);
  memcpy(p, far_indices, sizeof(far_indices));
  IDirect3DIndexBuffer9_Unlock(ib);
  CHECK("dip_index_beyond_numvertices", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2));
  CHECK("dpup_ok", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 24));
  CHECK("dpup_stride_0", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 0));
  CHECK("dpup_stride_below_fvf", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 1, quad, 12));
  CHECK("dpup_count_0", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 0, quad, 24));
  CHECK("dipup_ok", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 2, ok_indices, D3DFMT_INDEX16, quad, 24));
  CHECK("dipup_index_beyond_numvertices", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 2, far_indices, D3DFMT_INDEX16, quad, 24));
  CHECK("dipup_format_a8r8g8b8", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 2, ok_indices, D3DFMT_A8R8G8B8, quad, 24));
  CHECK("dipup_stride_0", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 2, ok_indices, D3DFMT_INDEX16, quad, 0));
  CHECK("dipup_numvertices_0", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 0, 2, ok_indices, D3DFMT_INDEX16, quad, 24));
  CHECK("rs_cullmode_7", IDirect3DDevice9_SetRenderState(dev, D3DRS_CULLMODE, 7));
  CHECK("rs_fillmode_0", IDirect3DDevice9_SetRenderState(dev, D3DRS_FILLMODE, 0));
  CHECK("rs_zfunc_9", IDirect3DDevice9_SetRenderState(dev, D3DRS_ZFUNC, 9));
  CHECK("rs_srcblend_99", IDirect3DDevice9_SetRenderState(dev, D3DRS_SRCBLEND, 99));
  CHECK("dpup_after_bad_states", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 24));
  CHECK("rs_cullmode_7_reads_back", (IDirect3DDevice9_GetRenderState(dev, D3DRS_CULLMODE, &rs), rs == 7 ? D3D_OK : E_FAIL));
  CHECK("end_scene", IDirect3DDevice9_EndScene(dev));
  CHECK("end_scene_twice", IDirect3DDevice9_EndScene(dev));

  /* --- outside a scene --- */
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 24);
  IDirect3DDevice9_SetIndices(dev, ib);
  CHECK("dp_outside_scene", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 1));
  CHECK("dip_outside_scene", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 3, 3, 1));
  CHECK("dpup_outside_scene", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 24));
  CHECK("dipup_outside_scene", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 2, ok_indices, D3DFMT_INDEX16, quad, 24));
  CHECK("clear_outside_scene", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0, 1.0f, 0));

  /* --- viewport and clear --- */
  CHECK("vp_ok", viewport(0, 0, 64, 64, 0.0f, 1.0f));
  CHECK("vp_width_0", viewport(0, 0, 0, 64, 0.0f, 1.0f));
  CHECK("vp_beyond_target", viewport(32, 0, 64, 64, 0.0f, 1.0f));
  CHECK("vp_minz_gt_maxz", viewport(0, 0, 64, 64, 0.9f, 0.1f));
  CHECK("vp_maxz_2", viewport(0, 0, 64, 64, 0.0f, 2.0f));
  viewport(0, 0, 64, 64, 0.0f, 1.0f);
  CHECK("clear_flags_0", IDirect3DDevice9_Clear(dev, 0, NULL, 0, 0, 1.0f, 0));
  CHECK("clear_z_2", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_ZBUFFER, 0, 2.0f, 0));
  CHECK("clear_count_without_rects", IDirect3DDevice9_Clear(dev, 1, NULL, D3DCLEAR_TARGET, 0, 1.0f, 0));
  CHECK("light_enable_huge_index", IDirect3DDevice9_LightEnable(dev, 0xFFFFFFFFu, TRUE));

  /* --- issue 10: what draws and viewports D3D9 accepts, and what they render (64x64, lighting off:
   * the quad is white on black). `*_renders*` checks compare the image with the reference one. --- */
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_CULLMODE, D3DCULL_NONE);
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL);
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 24);
  set_indices(ib, ok_indices);
  IDirect3DDevice9_SetIndices(dev, ib);
  IDirect3DDevice9_BeginScene(dev);
  empty = image_hash();
  IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2);
  quad_image = image_hash();
  /* negative BaseVertexIndex with base + index >= 0 */
  set_indices(ib, shifted_indices);
  CHECK("dip_base_negative_in_range", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, -1, 1, 4, 0, 2));
  CHECK("dip_base_negative_renders_as_base_0", renders(quad_image, empty));
  CHECK("dip_base_negative_min_0", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, -1, 0, 5, 0, 2));
  CHECK("dip_base_negative_min_0_renders", renders(quad_image, empty));
  set_indices(ib, ok_indices);
  /* indices outside MinVertexIndex .. MinVertexIndex + NumVertices - 1 */
  CHECK("dip_numvertices_0_renders", (IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 0, 0, 2),
                                      renders(quad_image, empty)));
  CHECK("dip_min_index_2_renders", (IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 2, 2, 0, 2),
                                    renders(quad_image, empty)));
  CHECK("dipup_index_beyond_numvertices_in_data", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST,
        0, 4, 2, high_indices, D3DFMT_INDEX16, quad8, 24));
  CHECK("dipup_index_beyond_numvertices_renders", renders(quad_image, empty));
  CHECK("dipup_numvertices_8_renders", (IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 8, 2,
        high_indices, D3DFMT_INDEX16, quad8, 24), renders(quad_image, empty)));
  CHECK("dipup_min_index_4", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 4, 4, 2,
        high_indices, D3DFMT_INDEX16, quad8, 24));
  CHECK("dipup_min_index_4_renders", renders(quad_image, empty));
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 24);
  IDirect3DDevice9_SetIndices(dev, ib);
  /* zero-primitive draws of every form */
  CHECK("dp_count_0_start_beyond_vb", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 1000, 0));
  CHECK("dip_count_0", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 0));
  CHECK("dip_count_0_numvertices_0", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 0, 0, 0));
  CHECK("dip_count_0_start_beyond_ib", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 100, 0));
  CHECK("dip_count_0_base_beyond_vb", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 1000, 0, 4, 0, 0));
  CHECK("dpup_count_0_stride_0", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, quad, 0));
  CHECK("dipup_count_0", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 0, ok_indices,
        D3DFMT_INDEX16, quad, 24));
  CHECK("dipup_count_0_numvertices_0", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 0, 0,
        ok_indices, D3DFMT_INDEX16, quad, 24));
  CHECK("dipup_count_0_stride_0", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 0,
        ok_indices, D3DFMT_INDEX16, quad, 0));
  CHECK("dipup_count_0_format_a8r8g8b8", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 0,
        ok_indices, D3DFMT_A8R8G8B8, quad, 24));
  CHECK("count_0_draws_render_nothing", renders_nothing(empty));
  CHECK("count_0_up_draws_keep_stream_0", bound_stream() == vb ? D3D_OK : E_FAIL);
  CHECK("count_0_up_draws_keep_indices", bound_indices() == ib ? D3D_OK : E_FAIL);
  IDirect3DDevice9_SetStreamSource(dev, 0, NULL, 0, 0);
  CHECK("dp_count_0_no_stream", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0));
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 24);
  IDirect3DDevice9_SetIndices(dev, NULL);
  CHECK("dip_count_0_no_indices", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 0));
  IDirect3DDevice9_SetIndices(dev, ib);
  IDirect3DDevice9_SetFVF(dev, 0);
  CHECK("dp_count_0_fvf_0", IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0));
  CHECK("dip_count_0_fvf_0", IDirect3DDevice9_DrawIndexedPrimitive(dev, D3DPT_TRIANGLELIST, 0, 0, 4, 0, 0));
  CHECK("dpup_count_0_fvf_0", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, quad, 24));
  CHECK("dipup_count_0_fvf_0", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 0, ok_indices,
        D3DFMT_INDEX16, quad, 24));
  /* the FVF: 0, and bits no FVF defines */
  CHECK("get_fvf_after_set_fvf_0_is_the_previous", fvf_now() == (D3DFVF_XYZ | D3DFVF_NORMAL) ? D3D_OK : E_FAIL);
  CHECK("dpup_fvf_0", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 24));
  CHECK("dipup_fvf_0", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 2, ok_indices,
        D3DFMT_INDEX16, quad, 24));
  CHECK("fvf_0_draws_render_the_previous_fvf", renders(quad_image, empty));
  CHECK("fresh_device_dpup_without_fvf", fresh_device_draw(2, TRUE));
  CHECK("fresh_device_dpup_count_0_without_fvf", fresh_device_draw(0, TRUE));
  CHECK("fresh_device_dp_count_0_without_fvf", fresh_device_draw(0, FALSE));
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL | 0x8000);
  CHECK("dpup_fvf_unknown_bit_0x8000", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 24));
  CHECK("dpup_fvf_unknown_bit_0x8000_renders", renders(quad_image, empty));
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL | 0x80000000);
  CHECK("dpup_fvf_texformat_bits", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 24));
  CHECK("dpup_fvf_texformat_bits_renders", renders(quad_image, empty));
  IDirect3DDevice9_SetFVF(dev, 0xFFFFFFFFu);
  CHECK("dpup_fvf_all_bits", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad8, 24));
  image_hash();
  /* strides: below the FVF size (vertices overlap), and huge */
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL);
  CHECK("dpup_stride_12_renders_as_repacked", (IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 1, quad, 12),
                                               image_hash() == empty ? E_FAIL : D3D_OK));
  CHECK("dpup_stride_huge_one_point", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_POINTLIST, 1, quad, 0x7FFFFFFFu));
  CHECK("dpup_stride_max_one_point", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_POINTLIST, 1, quad, 0xFFFFFFFFu));
  CHECK("dpup_stride_4096_one_point", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_POINTLIST, 1, quad, 4096));
  image_hash();
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 12);
  CHECK("dp_stride_12_renders", (IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLESTRIP, 0, 1),
                                 image_hash() == empty ? E_FAIL : D3D_OK));
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 0);
  CHECK("dp_stride_0_triangles_render_nothing", (IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLESTRIP, 0, 2),
                                                 renders_nothing(empty)));
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 24);
  IDirect3DDevice9_EndScene(dev);

  /* --- viewports beyond the target or of size 0, and what draws and clears in them do --- */
  CHECK("vp_height_0", viewport(0, 0, 64, 0, 0.0f, 1.0f));
  CHECK("vp_x_at_right_edge_width_0", viewport(64, 0, 0, 64, 0.0f, 1.0f));
  CHECK("vp_beyond_target_y", viewport(0, 32, 64, 64, 0.0f, 1.0f));
  CHECK("vp_x_beyond_target", viewport(65, 0, 1, 1, 0.0f, 1.0f));
  CHECK("vp_huge", viewport(0, 0, 10000, 10000, 0.0f, 1.0f));
  CHECK("vp_wraps", viewport(0xFFFFFFF0u, 0, 32, 64, 0.0f, 1.0f));
  IDirect3DDevice9_BeginScene(dev);
  viewport(0, 0, 0, 64, 0.0f, 1.0f);
  IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad, 24);
  CHECK("vp_width_0_draw_renders_nothing", (viewport(0, 0, 64, 64, 0.0f, 1.0f), renders_nothing(empty)));
  viewport(0, 0, 0, 64, 0.0f, 1.0f);
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0);
  CHECK("vp_width_0_clear_clears_nothing", (viewport(0, 0, 64, 64, 0.0f, 1.0f), renders_nothing(empty)));
  IDirect3DDevice9_EndScene(dev);
  viewport(0, 0, 64, 64, 0.0f, 1.0f);

  /* --- Clear with flag bits D3DCLEAR does not define --- */
  CHECK("clear_flags_unknown_bit", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | 0x10, 0, 1.0f, 0));
  CHECK("clear_flags_only_unknown_bits", IDirect3DDevice9_Clear(dev, 0, NULL, 0xFFFFFFF0u, 0, 1.0f, 0));
  CHECK("clear_flags_all_bits", IDirect3DDevice9_Clear(dev, 0, NULL, 0xFFFFFFFFu, 0, 1.0f, 0));

  /* --- issue 12: texture stage states, sampler states, textures. `*_value` checks print the DWORD a Get
   * wrote (0xdeadbeef: it wrote none), `gettex_*_is` what GetTexture wrote (0 NULL, 1 the texture). --- */
  {
    unsigned int i;
    IDirect3DTexture9 *tex = NULL, *other_tex = NULL;
    IDirect3DDevice9 *other = NULL;
    D3DLOCKED_RECT lr;
    float tquad[4][5] = {{-1, -1, 0.5f, 0, 1}, {-1, 1, 0.5f, 0, 0}, {1, -1, 0.5f, 1, 1}, {1, 1, 0.5f, 1, 0}};

    CHECK("tss_stage_8", set_tss(8, D3DTSS_COLOROP, D3DTOP_SELECTARG1));
    CHECK("gtss_stage_8", get_tss_hr(8, D3DTSS_COLOROP));
    CHECK("gtss_stage_8_value", get_tss_value(8, D3DTSS_COLOROP));
    CHECK("tss_stage_31", set_tss(31, D3DTSS_COLOROP, D3DTOP_SELECTARG1));
    CHECK("gtss_stage_31", get_tss_hr(31, D3DTSS_COLOROP));
    CHECK("gtss_stage_31_value", get_tss_value(31, D3DTSS_COLOROP));
    CHECK("tss_stage_0xffffffff", set_tss(0xFFFFFFFFu, D3DTSS_COLOROP, D3DTOP_SELECTARG1));
    CHECK("gtss_stage_0xffffffff", get_tss_hr(0xFFFFFFFFu, D3DTSS_COLOROP));
    CHECK("gtss_stage_0xffffffff_value", get_tss_value(0xFFFFFFFFu, D3DTSS_COLOROP));
    CHECK("gtss_stage_0_colorop_after_bad_stages_value", get_tss_value(0, D3DTSS_COLOROP));
    CHECK("tss_type_0", set_tss(0, 0, 0x12345678));
    CHECK("gtss_type_0", get_tss_hr(0, 0));
    CHECK("gtss_type_0_value", get_tss_value(0, 0));
    CHECK("tss_type_12", set_tss(0, 12, 0x12345678));
    CHECK("gtss_type_12", get_tss_hr(0, 12));
    CHECK("gtss_type_12_value", get_tss_value(0, 12));
    CHECK("tss_type_13", set_tss(0, 13, 0x12345678));
    CHECK("gtss_type_13", get_tss_hr(0, 13));
    CHECK("gtss_type_13_value", get_tss_value(0, 13));
    CHECK("tss_type_14", set_tss(0, 14, 0x12345678));
    CHECK("gtss_type_14", get_tss_hr(0, 14));
    CHECK("gtss_type_14_value", get_tss_value(0, 14));
    CHECK("tss_type_15", set_tss(0, 15, 0x12345678));
    CHECK("gtss_type_15", get_tss_hr(0, 15));
    CHECK("gtss_type_15_value", get_tss_value(0, 15));
    CHECK("tss_type_16", set_tss(0, 16, 0x12345678));
    CHECK("gtss_type_16", get_tss_hr(0, 16));
    CHECK("gtss_type_16_value", get_tss_value(0, 16));
    CHECK("tss_type_17", set_tss(0, 17, 0x12345678));
    CHECK("gtss_type_17", get_tss_hr(0, 17));
    CHECK("gtss_type_17_value", get_tss_value(0, 17));
    CHECK("tss_type_18", set_tss(0, 18, 0x12345678));
    CHECK("gtss_type_18", get_tss_hr(0, 18));
    CHECK("gtss_type_18_value", get_tss_value(0, 18));
    CHECK("tss_type_19", set_tss(0, 19, 0x12345678));
    CHECK("gtss_type_19", get_tss_hr(0, 19));
    CHECK("gtss_type_19_value", get_tss_value(0, 19));
    CHECK("tss_type_20", set_tss(0, 20, 0x12345678));
    CHECK("gtss_type_20", get_tss_hr(0, 20));
    CHECK("gtss_type_20_value", get_tss_value(0, 20));
    CHECK("tss_type_21", set_tss(0, 21, 0x12345678));
    CHECK("gtss_type_21", get_tss_hr(0, 21));
    CHECK("gtss_type_21_value", get_tss_value(0, 21));
    CHECK("tss_type_25", set_tss(0, 25, 0x12345678));
    CHECK("gtss_type_25", get_tss_hr(0, 25));
    CHECK("gtss_type_25_value", get_tss_value(0, 25));
    CHECK("tss_type_29", set_tss(0, 29, 0x12345678));
    CHECK("gtss_type_29", get_tss_hr(0, 29));
    CHECK("gtss_type_29_value", get_tss_value(0, 29));
    CHECK("tss_type_30", set_tss(0, 30, 0x12345678));
    CHECK("gtss_type_30", get_tss_hr(0, 30));
    CHECK("gtss_type_30_value", get_tss_value(0, 30));
    CHECK("tss_type_31", set_tss(0, 31, 0x12345678));
    CHECK("gtss_type_31", get_tss_hr(0, 31));
    CHECK("gtss_type_31_value", get_tss_value(0, 31));
    CHECK("tss_type_33", set_tss(0, 33, 0x12345678));
    CHECK("gtss_type_33", get_tss_hr(0, 33));
    CHECK("gtss_type_33_value", get_tss_value(0, 33));
    CHECK("tss_type_34", set_tss(0, 34, 0x12345678));
    CHECK("gtss_type_34", get_tss_hr(0, 34));
    CHECK("gtss_type_34_value", get_tss_value(0, 34));
    CHECK("tss_type_256", set_tss(0, 256, 0x12345678));
    CHECK("gtss_type_256", get_tss_hr(0, 256));
    CHECK("gtss_type_256_value", get_tss_value(0, 256));
    CHECK("tss_type_0x7fffffff", set_tss(0, 0x7FFFFFFFu, 0x12345678));
    CHECK("gtss_type_0x7fffffff", get_tss_hr(0, 0x7FFFFFFFu));
    CHECK("gtss_type_0x7fffffff_value", get_tss_value(0, 0x7FFFFFFFu));
    CHECK("tss_type_0xffffffff", set_tss(0, 0xFFFFFFFFu, 0x12345678));
    CHECK("gtss_type_0xffffffff", get_tss_hr(0, 0xFFFFFFFFu));
    CHECK("gtss_type_0xffffffff_value", get_tss_value(0, 0xFFFFFFFFu));
    /* values D3D9 does not define for a defined state */
    CHECK("tss_colorop_0", set_tss(1, D3DTSS_COLOROP, 0));
    CHECK("gtss_colorop_0_value", get_tss_value(1, D3DTSS_COLOROP));
    CHECK("tss_colorop_27", set_tss(1, D3DTSS_COLOROP, 27));
    CHECK("gtss_colorop_27_value", get_tss_value(1, D3DTSS_COLOROP));
    CHECK("tss_colorarg1_7", set_tss(1, D3DTSS_COLORARG1, 7));
    CHECK("gtss_colorarg1_7_value", get_tss_value(1, D3DTSS_COLORARG1));
    CHECK("tss_resultarg_texture", set_tss(1, D3DTSS_RESULTARG, D3DTA_TEXTURE));
    CHECK("gtss_resultarg_texture_value", get_tss_value(1, D3DTSS_RESULTARG));
    CHECK("tss_texcoordindex_8", set_tss(1, D3DTSS_TEXCOORDINDEX, 8));
    CHECK("gtss_texcoordindex_8_value", get_tss_value(1, D3DTSS_TEXCOORDINDEX));
    CHECK("tss_ttff_0xffffffff", set_tss(1, D3DTSS_TEXTURETRANSFORMFLAGS, 0xFFFFFFFFu));
    CHECK("gtss_ttff_0xffffffff_value", get_tss_value(1, D3DTSS_TEXTURETRANSFORMFLAGS));
    CHECK("gtss_stage_7_colorop_default_value", get_tss_value(7, D3DTSS_COLOROP));
    CHECK("gtss_stage_7_texcoordindex_default_value", get_tss_value(7, D3DTSS_TEXCOORDINDEX));
    set_tss(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
    set_tss(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    set_tss(1, D3DTSS_RESULTARG, D3DTA_CURRENT);
    set_tss(1, D3DTSS_TEXCOORDINDEX, 1);
    set_tss(1, D3DTSS_TEXTURETRANSFORMFLAGS, 0);
    set_tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);

    CHECK("samp_sampler_15", set_samp(15, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_15", get_samp_hr(15, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_15_value", get_samp_value(15, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_16", set_samp(16, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_16", get_samp_hr(16, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_16_value", get_samp_value(16, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_255", set_samp(255, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_255", get_samp_hr(255, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_255_value", get_samp_value(255, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_256", set_samp(256, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_256", get_samp_hr(256, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_256_value", get_samp_value(256, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_257", set_samp(257, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_257", get_samp_hr(257, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_257_value", get_samp_value(257, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_258", set_samp(258, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_258", get_samp_hr(258, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_258_value", get_samp_value(258, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_259", set_samp(259, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_259", get_samp_hr(259, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_259_value", get_samp_value(259, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_260", set_samp(260, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_260", get_samp_hr(260, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_260_value", get_samp_value(260, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_261", set_samp(261, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_261", get_samp_hr(261, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_261_value", get_samp_value(261, D3DSAMP_MAGFILTER));
    CHECK("samp_sampler_0xffffffff", set_samp(0xFFFFFFFFu, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR));
    CHECK("gsamp_sampler_0xffffffff", get_samp_hr(0xFFFFFFFFu, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_0xffffffff_value", get_samp_value(0xFFFFFFFFu, D3DSAMP_MAGFILTER));
    CHECK("gsamp_sampler_0_magfilter_after_bad_samplers_value", get_samp_value(0, D3DSAMP_MAGFILTER));
    CHECK("samp_type_0", set_samp(0, 0, 0x12345678));
    CHECK("gsamp_type_0", get_samp_hr(0, 0));
    CHECK("gsamp_type_0_value", get_samp_value(0, 0));
    CHECK("samp_type_14", set_samp(0, 14, 0x12345678));
    CHECK("gsamp_type_14", get_samp_hr(0, 14));
    CHECK("gsamp_type_14_value", get_samp_value(0, 14));
    CHECK("samp_type_256", set_samp(0, 256, 0x12345678));
    CHECK("gsamp_type_256", get_samp_hr(0, 256));
    CHECK("gsamp_type_256_value", get_samp_value(0, 256));
    CHECK("samp_type_0xffffffff", set_samp(0, 0xFFFFFFFFu, 0x12345678));
    CHECK("gsamp_type_0xffffffff", get_samp_hr(0, 0xFFFFFFFFu));
    CHECK("gsamp_type_0xffffffff_value", get_samp_value(0, 0xFFFFFFFFu));
    CHECK("samp_magfilter_99", set_samp(0, D3DSAMP_MAGFILTER, 99));
    CHECK("gsamp_magfilter_99_value", get_samp_value(0, D3DSAMP_MAGFILTER));
    CHECK("samp_addressu_0", set_samp(0, D3DSAMP_ADDRESSU, 0));
    CHECK("gsamp_addressu_0_value", get_samp_value(0, D3DSAMP_ADDRESSU));
    set_samp(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
    set_samp(0, D3DSAMP_ADDRESSU, D3DTADDRESS_WRAP);

    /* textures: creation and locks */
    CHECK("tex_create_width_0", create_tex(0, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    CHECK("tex_create_height_0", create_tex(4, 0, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    CHECK("tex_create_levels_beyond_chain", create_tex(4, 4, 4, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    CHECK("tex_levels_4x4_levels_0_value", tex_levels(4, 4, 0));
    CHECK("tex_levels_8x2_levels_0_value", tex_levels(8, 2, 0));
    CHECK("tex_levels_4x4_levels_9_value", tex_levels(4, 4, 9));
    CHECK("tex_create_format_unknown", create_tex(4, 4, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED));
    CHECK("tex_create_format_index16", create_tex(4, 4, 1, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED));
    CHECK("tex_create_format_d24s8_managed", create_tex(4, 4, 1, 0, D3DFMT_D24S8, D3DPOOL_MANAGED));
    CHECK("tex_create_pool_7", create_tex(4, 4, 1, 0, D3DFMT_A8R8G8B8, (D3DPOOL)7));
    CHECK("tex_create_pool_scratch", create_tex(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH));
    CHECK("tex_create_pool_systemmem", create_tex(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM));
    CHECK("tex_create_usage_rendertarget_managed", create_tex(4, 4, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8,
                                                              D3DPOOL_MANAGED));
    CHECK("tex_create_usage_bogus", create_tex(4, 4, 1, 0x80000000u, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    CHECK("tex_create_npot", create_tex(3, 5, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    CHECK("tex_create_dxt1_2x2", create_tex(2, 2, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
    CHECK("tex_create_dxt1_6x6", create_tex(6, 6, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED));
    CHECK("tex_create_huge", create_tex(65536, 65536, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    CHECK("tex_create_16384", create_tex(16384, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    CHECK("tex_create_16385", create_tex(16385, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED));
    IDirect3DDevice9_CreateTexture(dev, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex, NULL);
    CHECK("tex_lock_level_1_of_1", lock_level(tex, 1));
    CHECK("tex_unlock_not_locked", IDirect3DTexture9_UnlockRect(tex, 0));
    CHECK("tex_unlock_level_5", IDirect3DTexture9_UnlockRect(tex, 5));
    CHECK("tex_lock_twice", (IDirect3DTexture9_LockRect(tex, 0, &lr, NULL, 0),
                             IDirect3DTexture9_LockRect(tex, 0, &lr, NULL, 0)));
    IDirect3DTexture9_UnlockRect(tex, 0);
    IDirect3DTexture9_UnlockRect(tex, 0);
    IDirect3DTexture9_LockRect(tex, 0, &lr, NULL, 0);
    for (i = 0; i < 4; ++i) memset((BYTE *)lr.pBits + i * lr.Pitch, 0xff, 16);
    IDirect3DTexture9_UnlockRect(tex, 0);

    /* SetTexture/GetTexture on stages beyond 0..7 */
    CHECK("settex_stage_0", IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_0_is", get_tex_is(0, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_8", IDirect3DDevice9_SetTexture(dev, 8, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_8", get_tex_hr(8));
    CHECK("gettex_stage_8_is", get_tex_is(8, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_8_null", IDirect3DDevice9_SetTexture(dev, 8, NULL));
    CHECK("settex_stage_15", IDirect3DDevice9_SetTexture(dev, 15, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_15", get_tex_hr(15));
    CHECK("gettex_stage_15_is", get_tex_is(15, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_15_null", IDirect3DDevice9_SetTexture(dev, 15, NULL));
    CHECK("settex_stage_16", IDirect3DDevice9_SetTexture(dev, 16, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_16", get_tex_hr(16));
    CHECK("gettex_stage_16_is", get_tex_is(16, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_16_null", IDirect3DDevice9_SetTexture(dev, 16, NULL));
    CHECK("settex_stage_255", IDirect3DDevice9_SetTexture(dev, 255, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_255", get_tex_hr(255));
    CHECK("gettex_stage_255_is", get_tex_is(255, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_255_null", IDirect3DDevice9_SetTexture(dev, 255, NULL));
    CHECK("settex_stage_256", IDirect3DDevice9_SetTexture(dev, 256, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_256", get_tex_hr(256));
    CHECK("gettex_stage_256_is", get_tex_is(256, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_256_null", IDirect3DDevice9_SetTexture(dev, 256, NULL));
    CHECK("settex_stage_257", IDirect3DDevice9_SetTexture(dev, 257, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_257", get_tex_hr(257));
    CHECK("gettex_stage_257_is", get_tex_is(257, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_257_null", IDirect3DDevice9_SetTexture(dev, 257, NULL));
    CHECK("settex_stage_258", IDirect3DDevice9_SetTexture(dev, 258, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_258", get_tex_hr(258));
    CHECK("gettex_stage_258_is", get_tex_is(258, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_258_null", IDirect3DDevice9_SetTexture(dev, 258, NULL));
    CHECK("settex_stage_259", IDirect3DDevice9_SetTexture(dev, 259, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_259", get_tex_hr(259));
    CHECK("gettex_stage_259_is", get_tex_is(259, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_259_null", IDirect3DDevice9_SetTexture(dev, 259, NULL));
    CHECK("settex_stage_260", IDirect3DDevice9_SetTexture(dev, 260, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_260", get_tex_hr(260));
    CHECK("gettex_stage_260_is", get_tex_is(260, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_260_null", IDirect3DDevice9_SetTexture(dev, 260, NULL));
    CHECK("settex_stage_261", IDirect3DDevice9_SetTexture(dev, 261, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_261", get_tex_hr(261));
    CHECK("gettex_stage_261_is", get_tex_is(261, (IDirect3DBaseTexture9 *)tex));
    CHECK("settex_stage_261_null", IDirect3DDevice9_SetTexture(dev, 261, NULL));
    CHECK("settex_stage_0xffffffff", IDirect3DDevice9_SetTexture(dev, 0xFFFFFFFFu, (IDirect3DBaseTexture9 *)tex));
    CHECK("gettex_stage_0xffffffff", get_tex_hr(0xFFFFFFFFu));

    /* a texture of another device */
    {
      D3DPRESENT_PARAMETERS pp = params(64, 64);
      IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &other);
      if (other)
        IDirect3DDevice9_CreateTexture(other, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &other_tex, NULL);
      CHECK("settex_other_device", other_tex ? IDirect3DDevice9_SetTexture(dev, 1, (IDirect3DBaseTexture9 *)other_tex)
                                             : E_FAIL);
      CHECK("gettex_other_device_is", get_tex_is(1, (IDirect3DBaseTexture9 *)other_tex));
      IDirect3DDevice9_SetTexture(dev, 1, NULL);
      if (other_tex) IDirect3DTexture9_Release(other_tex);
      if (other) IDirect3DDevice9_Release(other);
    }

    /* a draw while the bound texture is locked (stage 0 MODULATE of the white texture and the white quad) */
    IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_TEX1);
    IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)tex);
    IDirect3DDevice9_BeginScene(dev);
    empty = image_hash();
    IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, tquad, 20);
    quad_image = image_hash();
    IDirect3DTexture9_LockRect(tex, 0, &lr, NULL, 0);
    CHECK("dpup_texture_locked", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, tquad, 20));
    CHECK("dpup_texture_locked_renders", renders(quad_image, empty));
    IDirect3DTexture9_UnlockRect(tex, 0);
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
    IDirect3DTexture9_LockRect(tex, 0, &lr, NULL, 0);
    CHECK("dpup_texture_locked_unsampled", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, tquad, 20));
    IDirect3DTexture9_UnlockRect(tex, 0);
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    image_hash();
    IDirect3DDevice9_EndScene(dev);
    IDirect3DDevice9_SetTexture(dev, 0, NULL);
    IDirect3DTexture9_Release(tex);
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL);

    /* texture transforms and the texture factor */
    CHECK("xform_15", set_xform(15));
    CHECK("get_xform_15", get_xform(15));
    CHECK("xform_16", set_xform(16));
    CHECK("get_xform_16", get_xform(16));
    CHECK("xform_17", set_xform(17));
    CHECK("get_xform_17", get_xform(17));
    CHECK("xform_18", set_xform(18));
    CHECK("get_xform_18", get_xform(18));
    CHECK("xform_19", set_xform(19));
    CHECK("get_xform_19", get_xform(19));
    CHECK("xform_20", set_xform(20));
    CHECK("get_xform_20", get_xform(20));
    CHECK("xform_21", set_xform(21));
    CHECK("get_xform_21", get_xform(21));
    CHECK("xform_22", set_xform(22));
    CHECK("get_xform_22", get_xform(22));
    CHECK("xform_23", set_xform(23));
    CHECK("get_xform_23", get_xform(23));
    CHECK("xform_24", set_xform(24));
    CHECK("get_xform_24", get_xform(24));
    CHECK("xform_25", set_xform(25));
    CHECK("get_xform_25", get_xform(25));
    CHECK("xform_255", set_xform(255));
    CHECK("get_xform_255", get_xform(255));
    CHECK("tfactor_default_value", render_state(D3DRS_TEXTUREFACTOR));
    CHECK("tfactor_set", IDirect3DDevice9_SetRenderState(dev, D3DRS_TEXTUREFACTOR, 0x12345678));
    CHECK("tfactor_value", render_state(D3DRS_TEXTUREFACTOR));
    IDirect3DDevice9_SetRenderState(dev, D3DRS_TEXTUREFACTOR, 0xFFFFFFFFu);
  }

  /* --- NULL pointers, last: Wine dereferences them (Windows' runtime returns D3DERR_INVALIDCALL) --- */
  CHECK("dpup_null_data", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, NULL, 24));
  CHECK("dipup_null_indices", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 4, 2, NULL, D3DFMT_INDEX16, quad, 24));
  CHECK("material_null", IDirect3DDevice9_SetMaterial(dev, NULL));
  IDirect3DDevice9_BeginScene(dev);
  CHECK("dpup_count_0_null_data", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, NULL, 24));
  CHECK("dipup_count_0_null_data", IDirect3DDevice9_DrawIndexedPrimitiveUP(dev, D3DPT_TRIANGLELIST, 0, 0, 0, NULL,
        D3DFMT_INDEX16, NULL, 24));
  IDirect3DDevice9_EndScene(dev);
  IDirect3DVertexBuffer9_Release(vb);
  IDirect3DIndexBuffer9_Release(ib);
  IDirect3DDevice9_Release(dev);
  IDirect3D9_Release(d3d);
  return 0;
}
