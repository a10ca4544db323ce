/* Vertex-input probe for a real Direct3D 9: vertex declarations (creation errors, SetFVF and
 * SetVertexDeclaration replacing each other), several streams, stream frequencies, what a fixed-function
 * draw reads from declared element types and for absent elements, and ProcessVertices. Prints
 * "<check> <value>" (an HRESULT, a value read back or a pixel as hex A8R8G8B8) for each; built and run by
 * tests/oracle/probe_vertex_input.py, its output is tests/oracle/vertex_input_probe.hr. A check that
 * crashes the runtime ends the output; the driver reruns the probe, skipping it (argv[1..]). */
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

#define END_ELEMENT {0xFF, 0, D3DDECLTYPE_UNUSED, 0, 0, 0}
#define W 64
#define H 64

static ULONG refs(IUnknown *u) {
  u->lpVtbl->AddRef(u);
  return u->lpVtbl->Release(u);
}

static IDirect3DVertexDeclaration9 *made;

static HRESULT create(const D3DVERTEXELEMENT9 *elements) {
  if (made) { IDirect3DVertexDeclaration9_Release(made); made = NULL; }
  return IDirect3DDevice9_CreateVertexDeclaration(dev, elements, &made);
}

static DWORD fvf(void) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetFVF(dev, &v);
  return v;
}

/* The declaration the device holds: 0 for none, else its element count (D3DDECL_END included) in the low
 * 8 bits and, above, the first element's Type (bits 8..15), Usage (16..23) and Offset (24..31). */
static DWORD current_decl(void) {
  IDirect3DVertexDeclaration9 *d = NULL;
  D3DVERTEXELEMENT9 e[MAXD3DDECLLENGTH + 1];
  UINT n = 0;
  if (FAILED(IDirect3DDevice9_GetVertexDeclaration(dev, &d))) return 0xffffffff;
  if (!d) return 0;
  IDirect3DVertexDeclaration9_GetDeclaration(d, NULL, &n);
  IDirect3DVertexDeclaration9_GetDeclaration(d, e, &n);
  IDirect3DVertexDeclaration9_Release(d);
  return n | (e[0].Type << 8) | (e[0].Usage << 16) | (e[0].Offset << 24);
}

/* Element i of the declaration the device holds: Stream | Offset << 8 | Type << 16 | Usage << 24, with
 * the UsageIndex in the Stream byte's high nibble. */
static DWORD current_element(UINT i) {
  IDirect3DVertexDeclaration9 *d = NULL;
  D3DVERTEXELEMENT9 e[MAXD3DDECLLENGTH + 1];
  UINT n = 0;
  if (FAILED(IDirect3DDevice9_GetVertexDeclaration(dev, &d)) || !d) return 0xffffffff;
  IDirect3DVertexDeclaration9_GetDeclaration(d, NULL, &n);
  IDirect3DVertexDeclaration9_GetDeclaration(d, e, &n);
  IDirect3DVertexDeclaration9_Release(d);
  if (i >= n) return 0xfffffffe;
  return (e[i].Stream | (e[i].UsageIndex << 4)) | (e[i].Offset << 8) | (e[i].Type << 16) | (e[i].Usage << 24);
}

static IDirect3DVertexDeclaration9 *current_pointer(void) {
  IDirect3DVertexDeclaration9 *d = NULL;
  IDirect3DDevice9_GetVertexDeclaration(dev, &d);
  if (d) IDirect3DVertexDeclaration9_Release(d);
  return d;
}

static DWORD pixel(int x, int y) {
  IDirect3DSurface9 *rt = NULL, *sys = NULL;
  D3DLOCKED_RECT lr;
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetRenderTarget(dev, 0, &rt);
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, W, H, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &sys, NULL);
  if (SUCCEEDED(IDirect3DDevice9_GetRenderTargetData(dev, rt, sys))) {
    IDirect3DSurface9_LockRect(sys, &lr, NULL, D3DLOCK_READONLY);
    v = ((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x] & 0x00ffffff;
    IDirect3DSurface9_UnlockRect(sys);
  }
  IDirect3DSurface9_Release(sys);
  IDirect3DSurface9_Release(rt);
  return v;
}

static IDirect3DVertexBuffer9 *vbs[4];

static void fill(int stream, const void *data, UINT size) {
  void *p;
  if (vbs[stream]) IDirect3DVertexBuffer9_Release(vbs[stream]);
  IDirect3DDevice9_CreateVertexBuffer(dev, size, 0, 0, D3DPOOL_MANAGED, &vbs[stream], NULL);
  IDirect3DVertexBuffer9_Lock(vbs[stream], 0, 0, &p, 0);
  memcpy(p, data, size);
  IDirect3DVertexBuffer9_Unlock(vbs[stream]);
}

/* A screen-filling quad of pretransformed positions (x, y, z, rhw) on stream 0, 16 bytes apart. */
static const float quad_t[4][4] = {
  {-0.5f, -0.5f, 0.5f, 1.0f}, {W - 0.5f, -0.5f, 0.5f, 1.0f},
  {-0.5f, H - 0.5f, 0.5f, 1.0f}, {W - 0.5f, H - 0.5f, 0.5f, 1.0f},
};

/* Clears to 0x00336699, draws the quad as a strip with the current declaration, reads the centre. */
static DWORD draw_quad(void) {
  HRESULT hr;
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff336699, 1.0f, 0);
  IDirect3DDevice9_BeginScene(dev);
  hr = IDirect3DDevice9_DrawPrimitive(dev, D3DPT_TRIANGLESTRIP, 0, 2);
  IDirect3DDevice9_EndScene(dev);
  if (FAILED(hr)) return hr;
  return pixel(W / 2, H / 2);
}

/* Draws a quad whose COLOR0 (stream 1, 4 vertices stride `stride`) is `type` with the bytes `data`. */
static DWORD color_as(BYTE type, const void *data, UINT stride) {
  D3DVERTEXELEMENT9 e[] = {
    {0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
    {1, 0, 0, 0, D3DDECLUSAGE_COLOR, 0},
    END_ELEMENT,
  };
  HRESULT hr;
  e[1].Type = type;
  hr = create(e);
  if (FAILED(hr)) return hr;
  fill(0, quad_t, sizeof(quad_t));
  fill(1, data, 4 * stride);
  IDirect3DDevice9_SetVertexDeclaration(dev, made);
  IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 16);
  IDirect3DDevice9_SetStreamSource(dev, 1, vbs[1], 0, stride);
  return draw_quad();
}

/* A 4x4 A8R8G8B8 texture on stage 0, texel (x, y) = 0xff000000 | x * 0x40 << 16 | y * 0x40 << 8 | 0x11,
 * point sampled, the stage SELECTARG1(TEXTURE). */
static IDirect3DTexture9 *tex;

static void set_texture(void) {
  D3DLOCKED_RECT lr;
  int x, y;
  IDirect3DDevice9_CreateTexture(dev, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex, NULL);
  IDirect3DTexture9_LockRect(tex, 0, &lr, NULL, 0);
  for (y = 0; y < 4; ++y)
    for (x = 0; x < 4; ++x)
      ((DWORD *)((BYTE *)lr.pBits + y * lr.Pitch))[x] = 0xff000000 | (x * 0x40 << 16) | (y * 0x40 << 8) | 0x11;
  IDirect3DTexture9_UnlockRect(tex, 0);
  IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)tex);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
}

static void unset_texture(void) {
  IDirect3DDevice9_SetTexture(dev, 0, NULL);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
  IDirect3DTexture9_Release(tex);
  tex = NULL;
}

/* Draws the textured quad whose TEXCOORD0 (stream 1, the same for all 4 vertices) is `type`. */
static DWORD texcoord_as(BYTE type, const void *one, UINT size) {
  D3DVERTEXELEMENT9 e[] = {
    {0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
    {1, 0, 0, 0, D3DDECLUSAGE_TEXCOORD, 0},
    END_ELEMENT,
  };
  BYTE data[4 * 16];
  HRESULT hr;
  int i;
  e[1].Type = type;
  hr = create(e);
  if (FAILED(hr)) return hr;
  for (i = 0; i < 4; ++i) memcpy(data + i * size, one, size);
  fill(0, quad_t, sizeof(quad_t));
  fill(1, data, 4 * size);
  IDirect3DDevice9_SetVertexDeclaration(dev, made);
  IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 16);
  IDirect3DDevice9_SetStreamSource(dev, 1, vbs[1], 0, size);
  return draw_quad();
}

/* Untransformed position of `type` (stream 0, 4 vertices of `size` bytes), identity transforms, white. */
static DWORD position_as(BYTE type, const void *data, UINT size) {
  D3DVERTEXELEMENT9 e[] = {
    {0, 0, 0, 0, D3DDECLUSAGE_POSITION, 0},
    END_ELEMENT,
  };
  HRESULT hr;
  e[0].Type = type;
  hr = create(e);
  if (FAILED(hr)) return hr;
  fill(0, data, 4 * size);
  IDirect3DDevice9_SetVertexDeclaration(dev, made);
  IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, size);
  return draw_quad();
}

static float f16(WORD h) { (void)h; return 0.0f; }

int main(int argc, char **argv) {
  WNDCLASSA wc;
  D3DPRESENT_PARAMETERS pp;
  D3DCAPS9 caps;
  IDirect3DVertexDeclaration9 *a = NULL, *b = NULL, *got = NULL, *p1, *p2;
  IDirect3DVertexBuffer9 *vb = NULL, *src = NULL, *dst = NULL;
  IDirect3DDevice9 *owner = NULL;
  D3DVERTEXELEMENT9 out[MAXD3DDECLLENGTH + 1];
  UINT n, offset, stride, setting;
  void *ptr;
  float *fp;
  DWORD *dp;
  int i;
  (void)f16;
  skipped = argv + 1;
  skipped_count = argc - 1;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, W, H, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  memset(&pp, 0, sizeof(pp));
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = W;
  pp.BackBufferHeight = H;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.EnableAutoDepthStencil = TRUE;
  pp.AutoDepthStencilFormat = D3DFMT_D24S8;
  pp.hDeviceWindow = window;
  printf("setup %08lx\n", (unsigned long)IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window,
      D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev));
  if (!dev) return 1;

  IDirect3DDevice9_GetDeviceCaps(dev, &caps);
  CHECK("caps_max_streams", caps.MaxStreams);
  CHECK("caps_max_stream_stride", caps.MaxStreamStride);
  CHECK("caps_decl_types", caps.DeclTypes);

  /* --- CreateVertexDeclaration: what it accepts --- */
  {
    D3DVERTEXELEMENT9 pos[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 empty[] = {END_ELEMENT};
    D3DVERTEXELEMENT9 unaligned[] = {{0, 2, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 unaligned_color[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                           {0, 13, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 duplicate[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                     {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 overlap[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                   {0, 4, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 stream15[] = {{15, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 stream16[] = {{16, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 unused_type[] = {{0, 0, D3DDECLTYPE_UNUSED, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 type18[] = {{0, 0, 18, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 usage14[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, 14, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 index16[] = {{0, 0, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 16}, END_ELEMENT};
    D3DVERTEXELEMENT9 index15[] = {{0, 0, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 15}, END_ELEMENT};
    D3DVERTEXELEMENT9 method1[] = {{0, 0, D3DDECLTYPE_FLOAT3, 1, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 method7[] = {{0, 0, D3DDECLTYPE_FLOAT3, 7, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 pos_short4[] = {{0, 0, D3DDECLTYPE_SHORT4, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 udec3[] = {{0, 0, D3DDECLTYPE_UDEC3, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 dec3n[] = {{0, 0, D3DDECLTYPE_DEC3N, 0, D3DDECLUSAGE_NORMAL, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 offset_big[] = {{0, 4096, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 tangent[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                   {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_TANGENT, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 two_streams[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                       {1, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                       {1, 4, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0}, END_ELEMENT};
    CHECK("create_null_elements", IDirect3DDevice9_CreateVertexDeclaration(dev, NULL, &a));
    CHECK("create_null_out", IDirect3DDevice9_CreateVertexDeclaration(dev, pos, NULL));
    CHECK("create_position", create(pos));
    CHECK("create_empty", create(empty));
    CHECK("create_unaligned", create(unaligned));
    CHECK("create_unaligned_color", create(unaligned_color));
    CHECK("create_duplicate_usage", create(duplicate));
    CHECK("create_overlapping", create(overlap));
    CHECK("create_stream_15", create(stream15));
    CHECK("create_stream_16", create(stream16));
    CHECK("create_type_unused", create(unused_type));
    CHECK("create_type_18", create(type18));
    CHECK("create_usage_14", create(usage14));
    CHECK("create_usage_index_15", create(index15));
    CHECK("create_usage_index_16", create(index16));
    CHECK("create_method_1", create(method1));
    CHECK("create_method_7", create(method7));
    CHECK("create_position_short4", create(pos_short4));
    CHECK("create_color_udec3", create(udec3));
    CHECK("create_normal_dec3n", create(dec3n));
    CHECK("create_offset_4096", create(offset_big));
    CHECK("create_tangent", create(tangent));
    CHECK("create_two_streams", create(two_streams));
    n = 0;
    CHECK("get_declaration_count_hr", IDirect3DVertexDeclaration9_GetDeclaration(made, NULL, &n));
    CHECK("get_declaration_count", n);
    memset(out, 0xcc, sizeof(out));
    CHECK("get_declaration_hr", IDirect3DVertexDeclaration9_GetDeclaration(made, out, &n));
    CHECK("get_declaration_end_stream", out[3].Stream);
    CHECK("get_declaration_end_type", out[3].Type);
    CHECK("get_declaration_2_offset", out[2].Offset);
    CHECK("get_declaration_get_device", IDirect3DVertexDeclaration9_GetDevice(made, &owner));
    CHECK("get_declaration_device_is_device", owner == dev);
    if (owner) IDirect3DDevice9_Release(owner);
    CHECK("refs_declaration", refs((IUnknown *)made));
  }

  /* --- SetVertexDeclaration and SetFVF replacing each other --- */
  {
    D3DVERTEXELEMENT9 pos[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 post[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 pos_color[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                     {0, 12, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    D3DVERTEXELEMENT9 pos_normal[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                      {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0}, END_ELEMENT};
    CHECK("fresh_get_vertex_declaration", current_decl());
    CHECK("fresh_get_fvf", fvf());
    IDirect3DDevice9_CreateVertexDeclaration(dev, pos, &a);
    IDirect3DDevice9_CreateVertexDeclaration(dev, pos_color, &b);
    CHECK("refs_a_created", refs((IUnknown *)a));
    CHECK("set_decl_position", IDirect3DDevice9_SetVertexDeclaration(dev, a));
    CHECK("refs_a_set", refs((IUnknown *)a));
    CHECK("fvf_after_decl_position", fvf());
    CHECK("get_decl_is_a", current_pointer() == a);
    IDirect3DDevice9_GetVertexDeclaration(dev, &got);
    CHECK("refs_a_after_get", refs((IUnknown *)a));
    if (got) IDirect3DVertexDeclaration9_Release(got);
    CHECK("set_decl_position_color", IDirect3DDevice9_SetVertexDeclaration(dev, b));
    CHECK("fvf_after_decl_position_color", fvf());
    IDirect3DDevice9_CreateVertexDeclaration(dev, post, &got);
    IDirect3DDevice9_SetVertexDeclaration(dev, got);
    CHECK("fvf_after_decl_positiont", fvf());
    IDirect3DVertexDeclaration9_Release(got);
    IDirect3DDevice9_CreateVertexDeclaration(dev, pos_normal, &got);
    IDirect3DDevice9_SetVertexDeclaration(dev, got);
    CHECK("fvf_after_decl_position_normal", fvf());
    IDirect3DVertexDeclaration9_Release(got);
    CHECK("set_fvf_xyz_diffuse", IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_DIFFUSE));
    CHECK("decl_after_fvf_xyz_diffuse", current_decl());
    CHECK("decl_after_fvf_xyz_diffuse_element_1", current_element(1));
    p1 = current_pointer();
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_DIFFUSE);
    CHECK("decl_after_same_fvf_is_same", current_pointer() == p1);
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ);
    p2 = current_pointer();
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_DIFFUSE);
    CHECK("decl_after_fvf_again_is_first", current_pointer() == p1);
    CHECK("decl_after_other_fvf_differs", p2 != p1);
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZRHW | D3DFVF_NORMAL | D3DFVF_PSIZE | D3DFVF_DIFFUSE | D3DFVF_SPECULAR |
                            D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE1(0) | D3DFVF_TEXCOORDSIZE4(1));
    CHECK("decl_after_fvf_all", current_decl());
    for (i = 0; i < 8; ++i) {
      char name[64];
      snprintf(name, sizeof(name), "decl_after_fvf_all_element_%d", i);
      CHECK(name, current_element(i));
    }
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZB3 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_NORMAL);
    CHECK("decl_after_fvf_xyzb3_ubyte4", current_decl());
    for (i = 0; i < 5; ++i) {
      char name[64];
      snprintf(name, sizeof(name), "decl_after_fvf_xyzb3_ubyte4_element_%d", i);
      CHECK(name, current_element(i));
    }
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZW | D3DFVF_DIFFUSE);
    CHECK("decl_after_fvf_xyzw", current_decl());
    CHECK("fvf_after_fvf_xyzw", fvf());
    IDirect3DDevice9_SetVertexDeclaration(dev, a);
    CHECK("fvf_after_decl_a_again", fvf());
    CHECK("set_fvf_0_after_decl", IDirect3DDevice9_SetFVF(dev, 0));
    CHECK("decl_after_fvf_0", current_pointer() == a);
    CHECK("set_decl_null", IDirect3DDevice9_SetVertexDeclaration(dev, NULL));
    CHECK("decl_after_null", current_decl());
    CHECK("fvf_after_decl_null", fvf());
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ);
    IDirect3DDevice9_SetVertexDeclaration(dev, NULL);
    CHECK("fvf_after_fvf_then_decl_null", fvf());
    IDirect3DDevice9_SetVertexDeclaration(dev, b);
    CHECK("refs_b_set_released", IDirect3DVertexDeclaration9_Release(b));
    CHECK("decl_b_after_release_still_current", current_decl());
    IDirect3DDevice9_SetVertexDeclaration(dev, a);
    CHECK("refs_a_release", IDirect3DVertexDeclaration9_Release(a));
    IDirect3DDevice9_SetVertexDeclaration(dev, NULL);
  }

  /* --- streams --- */
  IDirect3DDevice9_CreateVertexBuffer(dev, 256, 0, 0, D3DPOOL_MANAGED, &vb, NULL);
  CHECK("set_stream_15", IDirect3DDevice9_SetStreamSource(dev, 15, vb, 8, 20));
  CHECK("set_stream_16", IDirect3DDevice9_SetStreamSource(dev, 16, vb, 0, 20));
  got = NULL;
  offset = stride = 0xdeadbeef;
  CHECK("get_stream_15", IDirect3DDevice9_GetStreamSource(dev, 15, (IDirect3DVertexBuffer9 **)&got, &offset, &stride));
  CHECK("get_stream_15_offset", offset);
  CHECK("get_stream_15_stride", stride);
  CHECK("get_stream_15_is_vb", (void *)got == (void *)vb);
  if (got) IDirect3DVertexBuffer9_Release((IDirect3DVertexBuffer9 *)got);
  CHECK("get_stream_16", IDirect3DDevice9_GetStreamSource(dev, 16, (IDirect3DVertexBuffer9 **)&got, &offset, &stride));
  CHECK("set_stream_1_stride_0", IDirect3DDevice9_SetStreamSource(dev, 1, vb, 0, 0));
  CHECK("set_stream_1_offset_beyond", IDirect3DDevice9_SetStreamSource(dev, 1, vb, 1000, 16));
  CHECK("set_stream_1_offset_odd", IDirect3DDevice9_SetStreamSource(dev, 1, vb, 3, 16));
  CHECK("set_stream_1_stride_huge", IDirect3DDevice9_SetStreamSource(dev, 1, vb, 0, 4096));
  CHECK("set_stream_null", IDirect3DDevice9_SetStreamSource(dev, 15, NULL, 0, 0));
  setting = 0xdeadbeef;
  CHECK("get_freq_default_hr", IDirect3DDevice9_GetStreamSourceFreq(dev, 0, &setting));
  CHECK("get_freq_default", setting);
  CHECK("set_freq_0_indexed_2", IDirect3DDevice9_SetStreamSourceFreq(dev, 0, D3DSTREAMSOURCE_INDEXEDDATA | 2));
  CHECK("set_freq_1_instance_1", IDirect3DDevice9_SetStreamSourceFreq(dev, 1, D3DSTREAMSOURCE_INSTANCEDATA | 1));
  CHECK("set_freq_0_instance_1", IDirect3DDevice9_SetStreamSourceFreq(dev, 0, D3DSTREAMSOURCE_INSTANCEDATA | 1));
  CHECK("set_freq_0_both", IDirect3DDevice9_SetStreamSourceFreq(dev, 0, D3DSTREAMSOURCE_INSTANCEDATA | D3DSTREAMSOURCE_INDEXEDDATA | 1));
  CHECK("set_freq_1_3", IDirect3DDevice9_SetStreamSourceFreq(dev, 1, 3));
  CHECK("set_freq_1_0", IDirect3DDevice9_SetStreamSourceFreq(dev, 1, 0));
  CHECK("set_freq_16", IDirect3DDevice9_SetStreamSourceFreq(dev, 16, 1));
  IDirect3DDevice9_GetStreamSourceFreq(dev, 1, &setting);
  CHECK("get_freq_1", setting);
  IDirect3DDevice9_GetStreamSourceFreq(dev, 0, &setting);
  CHECK("get_freq_0", setting);
  IDirect3DDevice9_SetStreamSource(dev, 1, NULL, 0, 0);
  IDirect3DVertexBuffer9_Release(vb);

  /* --- drawing from declarations --- */
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_CULLMODE, D3DCULL_NONE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZENABLE, D3DZB_FALSE);
  {
    DWORD colors[4] = {0x80204060, 0x80204060, 0x80204060, 0x80204060};
    BYTE ubyte4n[4][4] = {{0x20, 0x40, 0x60, 0x80}, {0x20, 0x40, 0x60, 0x80}, {0x20, 0x40, 0x60, 0x80},
                          {0x20, 0x40, 0x60, 0x80}};
    float float4[4][4] = {{0.25f, 0.5f, 0.75f, 1.0f}, {0.25f, 0.5f, 0.75f, 1.0f}, {0.25f, 0.5f, 0.75f, 1.0f},
                          {0.25f, 0.5f, 0.75f, 1.0f}};
    float float3[4][3] = {{0.25f, 0.5f, 0.75f}, {0.25f, 0.5f, 0.75f}, {0.25f, 0.5f, 0.75f}, {0.25f, 0.5f, 0.75f}};
    float float1[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    short short4n[4][4] = {{8192, 16384, 24576, 32767}, {8192, 16384, 24576, 32767}, {8192, 16384, 24576, 32767},
                           {8192, 16384, 24576, 32767}};
    WORD ushort4n[4][4] = {{16384, 32768, 49152, 65535}, {16384, 32768, 49152, 65535},
                           {16384, 32768, 49152, 65535}, {16384, 32768, 49152, 65535}};
    WORD half4[4][4] = {{0x3400, 0x3800, 0x3a00, 0x3c00}, {0x3400, 0x3800, 0x3a00, 0x3c00},
                        {0x3400, 0x3800, 0x3a00, 0x3c00}, {0x3400, 0x3800, 0x3a00, 0x3c00}};
    BYTE ubyte4[4][4] = {{0, 1, 0, 1}, {0, 1, 0, 1}, {0, 1, 0, 1}, {0, 1, 0, 1}};
    short short4[4][4] = {{0, 1, 0, 1}, {0, 1, 0, 1}, {0, 1, 0, 1}, {0, 1, 0, 1}};
    CHECK("color_d3dcolor", color_as(D3DDECLTYPE_D3DCOLOR, colors, 4));
    CHECK("color_ubyte4n", color_as(D3DDECLTYPE_UBYTE4N, ubyte4n, 4));
    CHECK("color_float4", color_as(D3DDECLTYPE_FLOAT4, float4, 16));
    CHECK("color_float3", color_as(D3DDECLTYPE_FLOAT3, float3, 12));
    CHECK("color_float1", color_as(D3DDECLTYPE_FLOAT1, float1, 4));
    CHECK("color_short4n", color_as(D3DDECLTYPE_SHORT4N, short4n, 8));
    CHECK("color_ushort4n", color_as(D3DDECLTYPE_USHORT4N, ushort4n, 8));
    CHECK("color_float16_4", color_as(D3DDECLTYPE_FLOAT16_4, half4, 8));
    CHECK("color_ubyte4", color_as(D3DDECLTYPE_UBYTE4, ubyte4, 4));
    CHECK("color_short4", color_as(D3DDECLTYPE_SHORT4, short4, 8));
  }
  {
    /* pretransformed position alone: the diffuse colour D3D9 reads for a declaration without COLOR0 */
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0}, END_ELEMENT};
    create(e);
    fill(0, quad_t, sizeof(quad_t));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 16);
    CHECK("absent_color", draw_quad());
    IDirect3DDevice9_SetRenderState(dev, D3DRS_SPECULARENABLE, TRUE);
    CHECK("absent_color_specular_enabled", draw_quad());
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_SPECULAR);
    CHECK("absent_specular_selected", draw_quad());
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    IDirect3DDevice9_SetRenderState(dev, D3DRS_SPECULARENABLE, FALSE);
  }
  {
    /* COLOR1 on stream 2 with an offset: specular added */
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
                             {2, 4, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 1},
                             {1, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    DWORD diffuse[4] = {0xff200000, 0xff200000, 0xff200000, 0xff200000};
    DWORD specular[10] = {0, 0xff000040, 0, 0, 0xff000040, 0, 0, 0xff000040, 0, 0xff000040};
    create(e);
    fill(0, quad_t, sizeof(quad_t));
    fill(1, diffuse, sizeof(diffuse));
    fill(2, specular, sizeof(specular));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 16);
    IDirect3DDevice9_SetStreamSource(dev, 1, vbs[1], 0, 4);
    IDirect3DDevice9_SetStreamSource(dev, 2, vbs[2], 0, 12);
    IDirect3DDevice9_SetRenderState(dev, D3DRS_SPECULARENABLE, TRUE);
    CHECK("three_streams_specular", draw_quad());
    IDirect3DDevice9_SetRenderState(dev, D3DRS_SPECULARENABLE, FALSE);
    CHECK("three_streams", draw_quad());
    IDirect3DDevice9_SetStreamSource(dev, 2, NULL, 0, 0);
    CHECK("stream_unbound", draw_quad());
    IDirect3DDevice9_SetStreamSource(dev, 2, vbs[2], 4, 12);
    IDirect3DDevice9_SetRenderState(dev, D3DRS_SPECULARENABLE, TRUE);
    CHECK("stream_offset_4", draw_quad());
    IDirect3DDevice9_SetRenderState(dev, D3DRS_SPECULARENABLE, FALSE);
    IDirect3DDevice9_SetStreamSourceFreq(dev, 1, 1);
  }
  {
    /* stream frequencies on a fixed-function draw: instancing data on stream 1 */
    DWORD colors[4] = {0xff00ff00, 0xffff0000, 0xffff0000, 0xffff0000};
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
                             {1, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    create(e);
    fill(0, quad_t, sizeof(quad_t));
    fill(1, colors, sizeof(colors));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 16);
    IDirect3DDevice9_SetStreamSource(dev, 1, vbs[1], 0, 4);
    IDirect3DDevice9_SetStreamSourceFreq(dev, 0, D3DSTREAMSOURCE_INDEXEDDATA | 1);
    IDirect3DDevice9_SetStreamSourceFreq(dev, 1, D3DSTREAMSOURCE_INSTANCEDATA | 1);
    CHECK("instanced_draw_centre", draw_quad());
    CHECK("instanced_draw_corner", pixel(W - 4, H - 4));
    IDirect3DDevice9_SetStreamSourceFreq(dev, 0, 1);
    IDirect3DDevice9_SetStreamSourceFreq(dev, 1, 1);
    CHECK("plain_draw_corner", (draw_quad(), pixel(W - 4, H - 4)));
  }
  set_texture();
  {
    float float2[2] = {0.6f, 0.1f};
    float float1[1] = {0.6f};
    short short2n[2] = {19661, 29491};         /* 0.6, 0.9 */
    WORD ushort2n[2] = {39321, 6554};          /* 0.6, 0.1 */
    WORD half2[2] = {0x38cd, 0x3666};          /* 0.6, 0.4 */
    short short2[2] = {0, 0};
    BYTE ubyte4n[4] = {0x99, 0xe6, 0, 0};      /* 0.6, 0.9 */
    DWORD d3dcolor = 0x0019e699;               /* bytes 99 e6 19 00: r g b a = 0.1, 0.9, 0.6, 0 */
    CHECK("texcoord_float2", texcoord_as(D3DDECLTYPE_FLOAT2, float2, 8));
    CHECK("texcoord_float1", texcoord_as(D3DDECLTYPE_FLOAT1, float1, 4));
    CHECK("texcoord_short2n", texcoord_as(D3DDECLTYPE_SHORT2N, short2n, 4));
    CHECK("texcoord_ushort2n", texcoord_as(D3DDECLTYPE_USHORT2N, ushort2n, 4));
    CHECK("texcoord_float16_2", texcoord_as(D3DDECLTYPE_FLOAT16_2, half2, 4));
    CHECK("texcoord_short2", texcoord_as(D3DDECLTYPE_SHORT2, short2, 4));
    CHECK("texcoord_ubyte4n", texcoord_as(D3DDECLTYPE_UBYTE4N, ubyte4n, 4));
    CHECK("texcoord_d3dcolor", texcoord_as(D3DDECLTYPE_D3DCOLOR, &d3dcolor, 4));
  }
  {
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0}, END_ELEMENT};
    create(e);
    fill(0, quad_t, sizeof(quad_t));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 16);
    CHECK("absent_texcoord", draw_quad());
  }
  unset_texture();
  {
    /* untransformed positions of other types, identity transforms: a quad over the centre */
    short short4[4][4] = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}, {1, 1, 0, 1}};
    short short2[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
    WORD half4[4][4] = {{0xbc00, 0xbc00, 0, 0x3c00}, {0x3c00, 0xbc00, 0, 0x3c00}, {0xbc00, 0x3c00, 0, 0x3c00},
                        {0x3c00, 0x3c00, 0, 0x3c00}};
    float float4[4][4] = {{-1, -1, 0, 2}, {1, -1, 0, 2}, {-1, 1, 0, 2}, {1, 1, 0, 2}};
    float float2[4][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {-0.5f, 0.5f}, {0.5f, 0.5f}};
    CHECK("position_short4", position_as(D3DDECLTYPE_SHORT4, short4, 8));
    CHECK("position_short2", position_as(D3DDECLTYPE_SHORT2, short2, 4));
    CHECK("position_float16_4", position_as(D3DDECLTYPE_FLOAT16_4, half4, 8));
    CHECK("position_float4_w2_centre", position_as(D3DDECLTYPE_FLOAT4, float4, 16));
    CHECK("position_float2_centre", position_as(D3DDECLTYPE_FLOAT2, float2, 8));
    CHECK("position_float2_corner", pixel(4, 4));
  }
  {
    /* no position element at all */
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    DWORD colors[4] = {0xffff0000, 0xffff0000, 0xffff0000, 0xffff0000};
    create(e);
    fill(0, colors, sizeof(colors));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 4);
    CHECK("no_position", draw_quad());
  }
  {
    /* lit: NORMAL as FLOAT16_4 and SHORT4N beside FLOAT3, one directional light along -z */
    D3DLIGHT9 l;
    D3DMATERIAL9 m;
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                             {1, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0}, END_ELEMENT};
    float pos[4][3] = {{-1, -1, 0.5f}, {1, -1, 0.5f}, {-1, 1, 0.5f}, {1, 1, 0.5f}};
    float n3[4][3] = {{0, 0.6f, -0.8f}, {0, 0.6f, -0.8f}, {0, 0.6f, -0.8f}, {0, 0.6f, -0.8f}};
    WORD h4[4][4] = {{0, 0x38cd, 0xba66, 0}, {0, 0x38cd, 0xba66, 0}, {0, 0x38cd, 0xba66, 0}, {0, 0x38cd, 0xba66, 0}};
    short s4n[4][4] = {{0, 19661, -26214, 0}, {0, 19661, -26214, 0}, {0, 19661, -26214, 0}, {0, 19661, -26214, 0}};
    memset(&l, 0, sizeof(l));
    l.Type = D3DLIGHT_DIRECTIONAL;
    l.Diffuse.r = l.Diffuse.g = l.Diffuse.b = l.Diffuse.a = 1.0f;
    l.Direction.z = 1.0f;
    memset(&m, 0, sizeof(m));
    m.Diffuse.r = m.Diffuse.g = m.Diffuse.b = m.Diffuse.a = 1.0f;
    IDirect3DDevice9_SetLight(dev, 0, &l);
    IDirect3DDevice9_LightEnable(dev, 0, TRUE);
    IDirect3DDevice9_SetMaterial(dev, &m);
    IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, TRUE);
    IDirect3DDevice9_SetRenderState(dev, D3DRS_AMBIENT, 0);
    fill(0, pos, sizeof(pos));
    fill(1, n3, sizeof(n3));
    create(e);
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 12);
    IDirect3DDevice9_SetStreamSource(dev, 1, vbs[1], 0, 12);
    CHECK("lit_normal_float3", draw_quad());
    e[1].Type = D3DDECLTYPE_FLOAT16_4;
    create(e);
    fill(1, h4, sizeof(h4));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 1, vbs[1], 0, 8);
    CHECK("lit_normal_float16_4", draw_quad());
    e[1].Type = D3DDECLTYPE_SHORT4N;
    create(e);
    fill(1, s4n, sizeof(s4n));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 1, vbs[1], 0, 8);
    CHECK("lit_normal_short4n", draw_quad());
    {
      D3DVERTEXELEMENT9 e2[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, END_ELEMENT};
      create(e2);
      IDirect3DDevice9_SetVertexDeclaration(dev, made);
      CHECK("lit_absent_normal", draw_quad());
    }
    IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
    IDirect3DDevice9_LightEnable(dev, 0, FALSE);
  }
  {
    /* a draw whose declared stream has no buffer, and a declaration reading beyond stream 1's buffer */
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
                             {3, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    create(e);
    fill(0, quad_t, sizeof(quad_t));
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_SetStreamSource(dev, 0, vbs[0], 0, 16);
    IDirect3DDevice9_SetStreamSource(dev, 3, NULL, 0, 0);
    CHECK("draw_stream_3_unbound", draw_quad());
    IDirect3DDevice9_SetStreamSource(dev, 0, NULL, 0, 0);
    CHECK("draw_stream_0_unbound", draw_quad());
    IDirect3DDevice9_BeginScene(dev);
    CHECK("draw_up_with_decl_stream_3", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, quad_t, 16));
    IDirect3DDevice9_EndScene(dev);
  }
  {
    /* a decl draw through DrawPrimitiveUP: stream 0 only */
    D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
                             {0, 16, D3DDECLTYPE_UBYTE4N, 0, D3DDECLUSAGE_COLOR, 0}, END_ELEMENT};
    float v[4][5];
    BYTE rgba[4] = {0x00, 0x80, 0xff, 0xff};
    for (i = 0; i < 4; ++i) { memcpy(v[i], quad_t[i], 16); memcpy(&v[i][4], rgba, 4); }
    create(e);
    IDirect3DDevice9_SetVertexDeclaration(dev, made);
    IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0xff336699, 1.0f, 0);
    IDirect3DDevice9_BeginScene(dev);
    CHECK("draw_up_decl", IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, v, 20));
    IDirect3DDevice9_EndScene(dev);
    CHECK("draw_up_decl_pixel", pixel(W / 2, H / 2));
  }

  /* --- ProcessVertices --- */
  {
    struct { float x, y, z; DWORD c; float u, v; } s[4] = {
      {-0.5f, -0.5f, 0.0f, 0xffff0000, 0.0f, 0.25f}, {-0.5f, 0.5f, 0.25f, 0xff00ff00, 0.25f, 0.5f},
      {0.5f, -0.5f, 0.5f, 0xff0000ff, 0.5f, 0.75f}, {0.5f, 0.5f, 1.0f, 0xffffffff, 1.0f, 1.0f},
    };
    D3DMATRIX world, proj;
    D3DVIEWPORT9 vp = {8, 4, 48, 40, 0.25f, 0.75f};
    D3DVERTEXELEMENT9 dst_elements[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
                                        {0, 16, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                        {0, 20, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0}, END_ELEMENT};
    char name[64];
    memset(&world, 0, sizeof(world));
    world._11 = 0.5f; world._22 = 0.5f; world._33 = 1.0f; world._44 = 1.0f; world._41 = 0.25f;
    memset(&proj, 0, sizeof(proj));
    proj._11 = 1.0f; proj._22 = 1.0f; proj._33 = 1.0f; proj._44 = 1.0f; proj._34 = 0.5f; proj._44 = 1.0f;
    IDirect3DDevice9_CreateVertexBuffer(dev, sizeof(s), 0, D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1,
                                        D3DPOOL_SYSTEMMEM, &src, NULL);
    IDirect3DVertexBuffer9_Lock(src, 0, 0, &ptr, 0);
    memcpy(ptr, s, sizeof(s));
    IDirect3DVertexBuffer9_Unlock(src);
    IDirect3DDevice9_CreateVertexBuffer(dev, 8 * 28, 0, D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1,
                                        D3DPOOL_SYSTEMMEM, &dst, NULL);
    IDirect3DVertexBuffer9_Lock(dst, 0, 0, &ptr, 0);
    memset(ptr, 0xab, 8 * 28);
    IDirect3DVertexBuffer9_Unlock(dst);
    IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
    IDirect3DDevice9_SetTransform(dev, D3DTS_WORLD, &world);
    IDirect3DDevice9_SetTransform(dev, D3DTS_PROJECTION, &proj);
    IDirect3DDevice9_SetViewport(dev, &vp);
    IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1);
    IDirect3DDevice9_SetStreamSource(dev, 0, src, 0, 24);
    CHECK("pv_fvf", IDirect3DDevice9_ProcessVertices(dev, 0, 1, 4, dst, NULL, 0));
    IDirect3DVertexBuffer9_Lock(dst, 0, 0, &ptr, D3DLOCK_READONLY);
    dp = ptr;
    for (i = 0; i < 6 * 7; ++i) {
      snprintf(name, sizeof(name), "pv_fvf_dword_%d", i);
      CHECK(name, dp[i]);
    }
    IDirect3DVertexBuffer9_Unlock(dst);
    CHECK("pv_src_start_2", IDirect3DDevice9_ProcessVertices(dev, 2, 0, 2, dst, NULL, 0));
    IDirect3DVertexBuffer9_Lock(dst, 0, 0, &ptr, D3DLOCK_READONLY);
    fp = ptr;
    CHECK("pv_src_start_2_x", (DWORD)(fp[0] * 1000.0f));
    IDirect3DVertexBuffer9_Unlock(dst);
    CHECK("pv_donotcopydata", IDirect3DDevice9_ProcessVertices(dev, 0, 5, 1, dst, NULL, D3DPV_DONOTCOPYDATA));
    IDirect3DVertexBuffer9_Lock(dst, 0, 0, &ptr, D3DLOCK_READONLY);
    dp = ptr;
    for (i = 35; i < 42; ++i) {
      snprintf(name, sizeof(name), "pv_donotcopydata_dword_%d", i);
      CHECK(name, dp[i]);
    }
    IDirect3DVertexBuffer9_Unlock(dst);
    CHECK("pv_beyond_dest", IDirect3DDevice9_ProcessVertices(dev, 0, 6, 4, dst, NULL, 0));
    CHECK("pv_beyond_source", IDirect3DDevice9_ProcessVertices(dev, 2, 0, 4, dst, NULL, 0));
    CHECK("pv_count_0", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 0, dst, NULL, 0));
    CHECK("pv_null_dest", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 1, NULL, NULL, 0));
    {
      IDirect3DVertexBuffer9 *xyz = NULL;
      IDirect3DDevice9_CreateVertexBuffer(dev, 4 * 24, 0, D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1,
                                          D3DPOOL_SYSTEMMEM, &xyz, NULL);
      CHECK("pv_dest_not_xyzrhw", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 1, xyz, NULL, 0));
      IDirect3DVertexBuffer9_Release(xyz);
      IDirect3DDevice9_CreateVertexBuffer(dev, 4 * 28, 0, 0, D3DPOOL_SYSTEMMEM, &xyz, NULL);
      CHECK("pv_dest_no_fvf_no_decl", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 1, xyz, NULL, 0));
      create(dst_elements);
      CHECK("pv_dest_decl", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 4, xyz, made, 0));
      IDirect3DVertexBuffer9_Lock(xyz, 0, 0, &ptr, D3DLOCK_READONLY);
      dp = ptr;
      for (i = 0; i < 14; ++i) {
        snprintf(name, sizeof(name), "pv_dest_decl_dword_%d", i);
        CHECK(name, dp[i]);
      }
      IDirect3DVertexBuffer9_Unlock(xyz);
      IDirect3DVertexBuffer9_Release(xyz);
      IDirect3DDevice9_CreateVertexBuffer(dev, 4 * 28, 0, D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1,
                                          D3DPOOL_DEFAULT, &xyz, NULL);
      CHECK("pv_dest_pool_default", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 1, xyz, NULL, 0));
      IDirect3DVertexBuffer9_Release(xyz);
    }
    {
      /* outside the viewport and behind the eye: clipping flags aside, what is written */
      struct { float x, y, z; DWORD c; float u, v; } far_[2] = {
        {4.0f, 0.0f, 0.5f, 0xff123456, 0, 0}, {0.0f, 0.0f, -3.0f, 0xff654321, 0, 0}};
      IDirect3DVertexBuffer9_Lock(src, 0, 0, &ptr, 0);
      memcpy(ptr, far_, sizeof(far_));
      IDirect3DVertexBuffer9_Unlock(src);
      CHECK("pv_outside", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 2, dst, NULL, 0));
      IDirect3DVertexBuffer9_Lock(dst, 0, 0, &ptr, D3DLOCK_READONLY);
      dp = ptr;
      for (i = 0; i < 14; ++i) {
        snprintf(name, sizeof(name), "pv_outside_dword_%d", i);
        CHECK(name, dp[i]);
      }
      IDirect3DVertexBuffer9_Unlock(dst);
      IDirect3DVertexBuffer9_Lock(src, 0, 0, &ptr, 0);
      memcpy(ptr, s, sizeof(s));
      IDirect3DVertexBuffer9_Unlock(src);
    }
    {
      /* lit: a directional light, material diffuse, no vertex colour, destination with diffuse + specular */
      D3DLIGHT9 l;
      D3DMATERIAL9 m;
      IDirect3DVertexBuffer9 *lit_src = NULL, *lit_dst = NULL;
      float v[2][6] = {{0, 0, 0.5f, 0, 0, -1}, {0.25f, 0.25f, 0.5f, 0, 0.6f, -0.8f}};
      memset(&l, 0, sizeof(l));
      l.Type = D3DLIGHT_DIRECTIONAL;
      l.Diffuse.r = 1.0f; l.Diffuse.g = 0.5f; l.Diffuse.b = 0.25f; l.Diffuse.a = 1.0f;
      l.Specular.r = l.Specular.g = l.Specular.b = l.Specular.a = 1.0f;
      l.Direction.z = 1.0f;
      memset(&m, 0, sizeof(m));
      m.Diffuse.r = m.Diffuse.g = m.Diffuse.b = 1.0f; m.Diffuse.a = 0.5f;
      m.Specular.r = m.Specular.g = m.Specular.b = m.Specular.a = 1.0f;
      m.Power = 10.0f;
      IDirect3DDevice9_SetLight(dev, 0, &l);
      IDirect3DDevice9_LightEnable(dev, 0, TRUE);
      IDirect3DDevice9_SetMaterial(dev, &m);
      IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, TRUE);
      IDirect3DDevice9_SetRenderState(dev, D3DRS_SPECULARENABLE, TRUE);
      IDirect3DDevice9_CreateVertexBuffer(dev, sizeof(v), 0, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_SYSTEMMEM,
                                          &lit_src, NULL);
      IDirect3DVertexBuffer9_Lock(lit_src, 0, 0, &ptr, 0);
      memcpy(ptr, v, sizeof(v));
      IDirect3DVertexBuffer9_Unlock(lit_src);
      IDirect3DDevice9_CreateVertexBuffer(dev, 2 * 24, 0, D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR,
                                          D3DPOOL_SYSTEMMEM, &lit_dst, NULL);
      IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ | D3DFVF_NORMAL);
      IDirect3DDevice9_SetStreamSource(dev, 0, lit_src, 0, 24);
      CHECK("pv_lit", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 2, lit_dst, NULL, 0));
      IDirect3DVertexBuffer9_Lock(lit_dst, 0, 0, &ptr, D3DLOCK_READONLY);
      dp = ptr;
      for (i = 0; i < 12; ++i) {
        snprintf(name, sizeof(name), "pv_lit_dword_%d", i);
        CHECK(name, dp[i]);
      }
      IDirect3DVertexBuffer9_Unlock(lit_dst);
      /* vertex fog: linear, 0.25 .. 1 in view depth, into the specular alpha */
      IDirect3DDevice9_SetRenderState(dev, D3DRS_FOGENABLE, TRUE);
      IDirect3DDevice9_SetRenderState(dev, D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
      {
        float start = 0.25f, end = 1.0f;
        IDirect3DDevice9_SetRenderState(dev, D3DRS_FOGSTART, *(DWORD *)&start);
        IDirect3DDevice9_SetRenderState(dev, D3DRS_FOGEND, *(DWORD *)&end);
      }
      CHECK("pv_fog", IDirect3DDevice9_ProcessVertices(dev, 0, 0, 2, lit_dst, NULL, 0));
      IDirect3DVertexBuffer9_Lock(lit_dst, 0, 0, &ptr, D3DLOCK_READONLY);
      dp = ptr;
      for (i = 0; i < 12; ++i) {
        snprintf(name, sizeof(name), "pv_fog_dword_%d", i);
        CHECK(name, dp[i]);
      }
      IDirect3DVertexBuffer9_Unlock(lit_dst);
      IDirect3DDevice9_SetRenderState(dev, D3DRS_FOGENABLE, FALSE);
      IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
      IDirect3DVertexBuffer9_Release(lit_src);
      IDirect3DVertexBuffer9_Release(lit_dst);
    }
    {
      /* a hardware vertex processing device */
      IDirect3DDevice9 *hw = NULL;
      IDirect3DVertexBuffer9 *hs = NULL, *hd = NULL;
      D3DPRESENT_PARAMETERS pp2 = pp;
      HRESULT hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                           &pp2, &hw);
      if (SUCCEEDED(hr)) {
        IDirect3DDevice9_CreateVertexBuffer(hw, 96, 0, D3DFVF_XYZ, D3DPOOL_SYSTEMMEM, &hs, NULL);
        IDirect3DDevice9_CreateVertexBuffer(hw, 96, 0, D3DFVF_XYZRHW, D3DPOOL_SYSTEMMEM, &hd, NULL);
        IDirect3DDevice9_SetFVF(hw, D3DFVF_XYZ);
        IDirect3DDevice9_SetStreamSource(hw, 0, hs, 0, 12);
        CHECK("pv_hardware_device", IDirect3DDevice9_ProcessVertices(hw, 0, 0, 1, hd, NULL, 0));
        IDirect3DVertexBuffer9_Release(hs);
        IDirect3DVertexBuffer9_Release(hd);
        IDirect3DDevice9_Release(hw);
      }
    }
    IDirect3DVertexBuffer9_Release(src);
    IDirect3DVertexBuffer9_Release(dst);
  }
  printf("done 0\n");
  return 0;
}
