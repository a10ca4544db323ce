/* Device-method probe for a real Direct3D 9: state blocks, queries, swap chains, Reset, reference
 * counts, ValidateDevice, gamma, cursor, clip status and the shader entry points a fixed-function
 * program calls. Prints "<check> <value>" (an HRESULT or a value read back, in hex) for each; built and
 * run by tests/oracle/probe_device.py, its output is tests/oracle/device_probe.hr. A check that crashes
 * the runtime ends the output; the driver reruns the probe, skipping it (argv[1..]). */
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

/* Every check runs (so that each leaves the device as the next expects), but those named on the command
 * line: checks that crashed the runtime in an earlier run, printed as "crash". The name goes out before
 * the call, so that a crash leaves it without a value. */
#define CHECK(name, expr) do { const char *n_ = (name); printf("%s ", n_); fflush(stdout); \
    if (is_skipped(n_)) printf("crash\n"); \
    else printf("%08lx\n", (unsigned long)(DWORD)(expr)); fflush(stdout); } while (0)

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

static ULONG refs(IUnknown *u) {
  u->lpVtbl->AddRef(u);
  return u->lpVtbl->Release(u);
}

static DWORD rs(D3DRENDERSTATETYPE s) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetRenderState(dev, s, &v);
  return v;
}

static DWORD tss(DWORD stage, D3DTEXTURESTAGESTATETYPE t) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetTextureStageState(dev, stage, t, &v);
  return v;
}

static DWORD samp(DWORD s, D3DSAMPLERSTATETYPE t) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetSamplerState(dev, s, t, &v);
  return v;
}

static DWORD world_11(void) {
  D3DMATRIX m;
  IDirect3DDevice9_GetTransform(dev, D3DTS_WORLD, &m);
  return (DWORD)(m._11 * 100.0f);
}

static DWORD set_world_11(float v) {
  D3DMATRIX m;
  memset(&m, 0, sizeof(m));
  m._11 = v; m._22 = m._33 = m._44 = 1.0f;
  return IDirect3DDevice9_SetTransform(dev, D3DTS_WORLD, &m);
}

static D3DLIGHT9 light_of(D3DLIGHTTYPE type, float r) {
  D3DLIGHT9 l;
  memset(&l, 0, sizeof(l));
  l.Type = type;
  l.Diffuse.r = r;
  l.Direction.z = 1.0f;
  l.Range = 10.0f;
  return l;
}

static DWORD light_r(DWORD i) {
  D3DLIGHT9 l;
  if (FAILED(IDirect3DDevice9_GetLight(dev, i, &l))) return 0xffffffff;
  return (DWORD)(l.Diffuse.r * 100.0f);
}

static DWORD light_enabled(DWORD i) {
  BOOL b = 0x77;
  if (FAILED(IDirect3DDevice9_GetLightEnable(dev, i, &b))) return 0xffffffff;
  return (DWORD)b;
}

static DWORD fvf(void) {
  DWORD v = 0xdeadbeef;
  IDirect3DDevice9_GetFVF(dev, &v);
  return v;
}

static DWORD viewport_w(void) {
  D3DVIEWPORT9 vp;
  IDirect3DDevice9_GetViewport(dev, &vp);
  return vp.Width;
}

static DWORD material_power(void) {
  D3DMATERIAL9 m;
  IDirect3DDevice9_GetMaterial(dev, &m);
  return (DWORD)m.Power;
}

static DWORD set_material_power(float p) {
  D3DMATERIAL9 m;
  memset(&m, 0, sizeof(m));
  m.Power = p;
  return IDirect3DDevice9_SetMaterial(dev, &m);
}

static IDirect3DStateBlock9 *sb;

static HRESULT create_sb(D3DSTATEBLOCKTYPE type) {
  if (sb) { IDirect3DStateBlock9_Release(sb); sb = NULL; }
  return IDirect3DDevice9_CreateStateBlock(dev, type, &sb);
}

static HRESULT apply_sb(void) { return sb ? IDirect3DStateBlock9_Apply(sb) : E_FAIL; }
static HRESULT capture_sb(void) { return sb ? IDirect3DStateBlock9_Capture(sb) : E_FAIL; }
static HRESULT end_sb(void) {
  if (sb) { IDirect3DStateBlock9_Release(sb); sb = NULL; }
  return IDirect3DDevice9_EndStateBlock(dev, &sb);
}

/* Sets one pixel-only, one vertex-only and several shared states to `v` (1 or 2 apart from defaults). */
static void set_mixed(DWORD v) {
  D3DLIGHT9 l = light_of(D3DLIGHT_DIRECTIONAL, (float)v);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_ZFUNC, v == 1 ? D3DCMP_ALWAYS : D3DCMP_GREATER);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_AMBIENT, v);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_FOGSTART, v);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_SHADEMODE, v == 1 ? D3DSHADE_FLAT : D3DSHADE_PHONG);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_CULLMODE, v == 1 ? D3DCULL_NONE : D3DCULL_CW);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_TEXTUREFACTOR, v);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_FOGCOLOR, v);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, v == 1 ? D3DTA_DIFFUSE : D3DTA_SPECULAR);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_TEXCOORDINDEX, v);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_CONSTANT, v);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAXANISOTROPY, v + 4);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_DMAPOFFSET, v);
  IDirect3DDevice9_SetFVF(dev, v == 1 ? D3DFVF_XYZ : D3DFVF_XYZRHW);
  set_world_11((float)v);
  set_material_power((float)v);
  IDirect3DDevice9_SetLight(dev, 0, &l);
  IDirect3DDevice9_LightEnable(dev, 0, v == 1);
  {
    D3DVIEWPORT9 vp = {0, 0, 60 + v, 60, 0.0f, 1.0f};
    IDirect3DDevice9_SetViewport(dev, &vp);
  }
}

static void report_mixed(const char *prefix) {
  char name[128];
#define R(field, value) do { snprintf(name, sizeof(name), "%s_%s", prefix, field); CHECK(name, value); } while (0)
  R("zfunc", rs(D3DRS_ZFUNC));
  R("ambient", rs(D3DRS_AMBIENT));
  R("fogstart", rs(D3DRS_FOGSTART));
  R("shademode", rs(D3DRS_SHADEMODE));
  R("cullmode", rs(D3DRS_CULLMODE));
  R("texturefactor", rs(D3DRS_TEXTUREFACTOR));
  R("fogcolor", rs(D3DRS_FOGCOLOR));
  R("colorarg1", tss(0, D3DTSS_COLORARG1));
  R("texcoordindex", tss(0, D3DTSS_TEXCOORDINDEX));
  R("constant", tss(0, D3DTSS_CONSTANT));
  R("maxanisotropy", samp(0, D3DSAMP_MAXANISOTROPY));
  R("dmapoffset", samp(0, D3DSAMP_DMAPOFFSET));
  R("fvf", fvf());
  R("world_11", world_11());
  R("material_power", material_power());
  R("light0_r", light_r(0));
  R("light0_enabled", light_enabled(0));
  R("viewport_w", viewport_w());
#undef R
}

static HRESULT new_device(DWORD behavior, IDirect3DDevice9 **out) {
  D3DPRESENT_PARAMETERS pp = params(64, 64);
  return IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, behavior, &pp, out);
}

static HRESULT reset(UINT w, UINT h) {
  D3DPRESENT_PARAMETERS pp = params(w, h);
  return IDirect3DDevice9_Reset(dev, &pp);
}

static DWORD bb_width(void) {
  IDirect3DSurface9 *s = NULL;
  D3DSURFACE_DESC d;
  d.Width = 0xdeadbeef;
  if (SUCCEEDED(IDirect3DDevice9_GetBackBuffer(dev, 0, 0, D3DBACKBUFFER_TYPE_MONO, &s))) {
    IDirect3DSurface9_GetDesc(s, &d);
    IDirect3DSurface9_Release(s);
  }
  return d.Width;
}

static HRESULT validate(DWORD *passes) {
  *passes = 0xdeadbeef;
  return IDirect3DDevice9_ValidateDevice(dev, passes);
}

int main(int argc, char **argv) {
  WNDCLASSA wc;
  DWORD passes, v;
  IDirect3DQuery9 *q = NULL;
  IDirect3DSwapChain9 *sc = NULL;
  IDirect3DVertexBuffer9 *vb = NULL;
  IDirect3DTexture9 *tex = NULL;
  IDirect3DSurface9 *surf = NULL, *bb = NULL;
  IDirect3DDevice9 *other = NULL;
  IDirect3DVertexShader9 *vs = (IDirect3DVertexShader9 *)0x1;
  IDirect3DPixelShader9 *ps = (IDirect3DPixelShader9 *)0x1;
  D3DDEVICE_CREATION_PARAMETERS cp;
  D3DDISPLAYMODE mode;
  D3DGAMMARAMP ramp;
  D3DRASTER_STATUS raster;
  D3DCLIPSTATUS9 clip;
  D3DPRESENT_PARAMETERS got_pp;
  float constants[8] = {0};
  BOOL data;
  skipped = argv + 1;
  skipped_count = argc - 1;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  printf("setup %08lx\n", (unsigned long)new_device(D3DCREATE_SOFTWARE_VERTEXPROCESSING, &dev));
  if (!dev) return 1;

  /* --- reference counts --- */
  CHECK("refs_device", refs((IUnknown *)dev));
  CHECK("refs_d3d", refs((IUnknown *)d3d));
  IDirect3DDevice9_CreateVertexBuffer(dev, 64, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, &vb, NULL);
  CHECK("refs_device_with_vb", refs((IUnknown *)dev));
  CHECK("refs_vb", refs((IUnknown *)vb));
  IDirect3DDevice9_SetStreamSource(dev, 0, vb, 0, 12);
  CHECK("refs_vb_bound", refs((IUnknown *)vb));
  IDirect3DDevice9_SetStreamSource(dev, 0, NULL, 0, 0);
  CHECK("refs_vb_release", IDirect3DVertexBuffer9_Release(vb));
  vb = NULL;
  CHECK("refs_device_vb_released", refs((IUnknown *)dev));
  IDirect3DDevice9_GetBackBuffer(dev, 0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
  CHECK("refs_device_with_back_buffer", refs((IUnknown *)dev));
  CHECK("refs_back_buffer", refs((IUnknown *)bb));
  CHECK("refs_back_buffer_release", IDirect3DSurface9_Release(bb));
  bb = NULL;
  CHECK("get_swap_chain_0", IDirect3DDevice9_GetSwapChain(dev, 0, &sc));
  CHECK("refs_device_with_swap_chain", refs((IUnknown *)dev));
  CHECK("refs_swap_chain", sc ? refs((IUnknown *)sc) : 0xffffffff);
  CHECK("swap_chain_get_back_buffer", sc ? IDirect3DSwapChain9_GetBackBuffer(sc, 0, D3DBACKBUFFER_TYPE_MONO, &bb) : E_FAIL);
  CHECK("swap_chain_get_back_buffer_1", sc ? IDirect3DSwapChain9_GetBackBuffer(sc, 1, D3DBACKBUFFER_TYPE_MONO, &surf) : E_FAIL);
  if (bb) { IDirect3DSurface9_Release(bb); bb = NULL; }
  CHECK("swap_chain_get_present_parameters", sc ? IDirect3DSwapChain9_GetPresentParameters(sc, &got_pp) : E_FAIL);
  CHECK("swap_chain_pp_width", got_pp.BackBufferWidth);
  CHECK("swap_chain_pp_count", got_pp.BackBufferCount);
  CHECK("swap_chain_get_display_mode", sc ? IDirect3DSwapChain9_GetDisplayMode(sc, &mode) : E_FAIL);
  CHECK("swap_chain_present", sc ? IDirect3DSwapChain9_Present(sc, NULL, NULL, NULL, NULL, 0) : E_FAIL);
  CHECK("swap_chain_release", sc ? IDirect3DSwapChain9_Release(sc) : 0xffffffff);
  sc = NULL;
  CHECK("get_swap_chain_1", IDirect3DDevice9_GetSwapChain(dev, 1, &sc));
  CHECK("get_number_of_swap_chains", IDirect3DDevice9_GetNumberOfSwapChains(dev));
  CHECK("create_state_block_all", create_sb(D3DSBT_ALL));
  CHECK("refs_device_with_state_block", refs((IUnknown *)dev));
  CHECK("state_block_release", IDirect3DStateBlock9_Release(sb));
  sb = NULL;
  CHECK("create_query_event", IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_EVENT, &q));
  CHECK("refs_device_with_query", refs((IUnknown *)dev));
  CHECK("query_release", q ? IDirect3DQuery9_Release(q) : 0xffffffff);
  q = NULL;
  {
    IDirect3D9 *again = NULL;
    CHECK("get_direct3d", IDirect3DDevice9_GetDirect3D(dev, &again));
    CHECK("refs_d3d_after_get_direct3d", refs((IUnknown *)d3d));
    if (again) IDirect3D9_Release(again);
  }

  /* --- shaders: the fixed-function program's calls --- */
  CHECK("set_vertex_shader_null", IDirect3DDevice9_SetVertexShader(dev, NULL));
  CHECK("get_vertex_shader", IDirect3DDevice9_GetVertexShader(dev, &vs));
  CHECK("get_vertex_shader_is_null", vs == NULL);
  CHECK("set_pixel_shader_null", IDirect3DDevice9_SetPixelShader(dev, NULL));
  CHECK("get_pixel_shader", IDirect3DDevice9_GetPixelShader(dev, &ps));
  CHECK("get_pixel_shader_is_null", ps == NULL);
  CHECK("set_vertex_shader_constant_f", IDirect3DDevice9_SetVertexShaderConstantF(dev, 0, constants, 2));
  CHECK("set_pixel_shader_constant_f", IDirect3DDevice9_SetPixelShaderConstantF(dev, 0, constants, 2));
  CHECK("get_npatch_mode_default", (DWORD)(IDirect3DDevice9_GetNPatchMode(dev) * 100.0f));
  CHECK("set_npatch_mode_2", IDirect3DDevice9_SetNPatchMode(dev, 2.0f));
  CHECK("get_npatch_mode_after_set", (DWORD)(IDirect3DDevice9_GetNPatchMode(dev) * 100.0f));
  IDirect3DDevice9_SetNPatchMode(dev, 0.0f);
  CHECK("set_current_texture_palette", IDirect3DDevice9_SetCurrentTexturePalette(dev, 0));
  CHECK("delete_patch_1", IDirect3DDevice9_DeletePatch(dev, 1));

  /* --- state blocks --- */
  CHECK("create_state_block_0", create_sb((D3DSTATEBLOCKTYPE)0));
  CHECK("create_state_block_4", create_sb((D3DSTATEBLOCKTYPE)4));
  CHECK("end_state_block_without_begin", end_sb());
  CHECK("begin_state_block", IDirect3DDevice9_BeginStateBlock(dev));
  CHECK("begin_state_block_twice", IDirect3DDevice9_BeginStateBlock(dev));
  CHECK("create_state_block_while_recording", create_sb(D3DSBT_ALL));
  set_mixed(1);
  {
    D3DLIGHT9 bad = light_of((D3DLIGHTTYPE)0, 9.0f);
    CHECK("recording_set_light_type_0", IDirect3DDevice9_SetLight(dev, 3, &bad));
  }
  CHECK("recording_get_zfunc", rs(D3DRS_ZFUNC));
  CHECK("recording_get_light0", light_r(0));
  CHECK("recording_get_world_11", world_11());
  CHECK("recording_clear", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0, 1.0f, 0));
  CHECK("end_state_block", end_sb());
  CHECK("end_state_block_twice", IDirect3DDevice9_EndStateBlock(dev, &sb));
  report_mixed("after_recording");
  CHECK("recorded_light3", light_r(3));
  CHECK("recorded_apply", apply_sb());
  report_mixed("recorded_applied");
  CHECK("recorded_light3_after_apply", light_r(3));
  set_mixed(2);
  CHECK("recorded_capture", capture_sb());
  set_mixed(1);
  CHECK("recorded_apply_captured", apply_sb());
  report_mixed("recorded_captured");

  /* Each type: set 1, create (captures 1), set 2, apply: what the type holds comes back to 1. */
  set_mixed(1);
  CHECK("create_all", create_sb(D3DSBT_ALL));
  set_mixed(2);
  CHECK("apply_all", apply_sb());
  report_mixed("all");
  set_mixed(1);
  CHECK("create_pixel", create_sb(D3DSBT_PIXELSTATE));
  set_mixed(2);
  CHECK("apply_pixel", apply_sb());
  report_mixed("pixel");
  set_mixed(1);
  CHECK("create_vertex", create_sb(D3DSBT_VERTEXSTATE));
  set_mixed(2);
  CHECK("apply_vertex", apply_sb());
  report_mixed("vertex");
  /* A light set after the block was made is not in it. */
  {
    D3DLIGHT9 l = light_of(D3DLIGHT_POINT, 5.0f);
    CHECK("create_all_for_lights", create_sb(D3DSBT_ALL));
    IDirect3DDevice9_SetLight(dev, 6, &l);
    CHECK("capture_all_for_lights", capture_sb());
    l.Diffuse.r = 7.0f;
    IDirect3DDevice9_SetLight(dev, 6, &l);
    CHECK("apply_all_for_lights", apply_sb());
    CHECK("light6_after_apply", light_r(6));
  }
  {
    IDirect3DStateBlock9 *recorded = NULL;
    create_sb(D3DSBT_ALL);
    IDirect3DDevice9_BeginStateBlock(dev);
    CHECK("apply_while_recording", apply_sb());
    CHECK("capture_while_recording", capture_sb());
    IDirect3DDevice9_EndStateBlock(dev, &recorded);
    if (recorded) IDirect3DStateBlock9_Release(recorded);
  }
  if (sb) { IDirect3DStateBlock9_Release(sb); sb = NULL; }

  /* --- queries --- */
  CHECK("create_query_event_null", IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_EVENT, NULL));
  CHECK("create_query_occlusion_null", IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_OCCLUSION, NULL));
  CHECK("create_query_timestamp_null", IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_TIMESTAMP, NULL));
  CHECK("create_query_vcache_null", IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_VCACHE, NULL));
  CHECK("create_query_7_null", IDirect3DDevice9_CreateQuery(dev, (D3DQUERYTYPE)7, NULL));
  CHECK("create_query_0_null", IDirect3DDevice9_CreateQuery(dev, (D3DQUERYTYPE)0, NULL));
  CHECK("create_query_event", IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_EVENT, &q));
  if (q) {
    data = 0x77;
    CHECK("event_get_data_size", IDirect3DQuery9_GetDataSize(q));
    CHECK("event_get_type", IDirect3DQuery9_GetType(q));
    CHECK("event_get_data_before_issue", IDirect3DQuery9_GetData(q, &data, sizeof(data), D3DGETDATA_FLUSH));
    CHECK("event_data_before_issue", data);
    CHECK("event_issue_begin", IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN));
    CHECK("event_issue_0", IDirect3DQuery9_Issue(q, 0));
    CHECK("event_issue_end", IDirect3DQuery9_Issue(q, D3DISSUE_END));
    data = 0x77;
    CHECK("event_get_data_flush", IDirect3DQuery9_GetData(q, &data, sizeof(data), D3DGETDATA_FLUSH));
    CHECK("event_data", data);
    CHECK("event_get_data_null_0", IDirect3DQuery9_GetData(q, NULL, 0, 0));
    CHECK("event_get_data_size_3", IDirect3DQuery9_GetData(q, &data, 3, 0));
    CHECK("event_get_data_size_8", IDirect3DQuery9_GetData(q, &data, 8, 0));
    CHECK("event_get_data_flags_2", IDirect3DQuery9_GetData(q, &data, sizeof(data), 2));
    IDirect3DQuery9_Release(q);
    q = NULL;
  }

  /* --- parameters, modes, raster status --- */
  CHECK("get_creation_parameters", IDirect3DDevice9_GetCreationParameters(dev, &cp));
  CHECK("creation_adapter", cp.AdapterOrdinal);
  CHECK("creation_device_type", cp.DeviceType);
  CHECK("creation_window_is_focus", cp.hFocusWindow == window);
  CHECK("creation_behavior", cp.BehaviorFlags);
  CHECK("get_display_mode_0", IDirect3DDevice9_GetDisplayMode(dev, 0, &mode));
  CHECK("display_mode_format", mode.Format);
  CHECK("display_mode_refresh_rate", mode.RefreshRate);
  CHECK("get_display_mode_1", IDirect3DDevice9_GetDisplayMode(dev, 1, &mode));
  CHECK("get_raster_status_0", IDirect3DDevice9_GetRasterStatus(dev, 0, &raster));
  CHECK("get_raster_status_1", IDirect3DDevice9_GetRasterStatus(dev, 1, &raster));
  v = IDirect3DDevice9_GetAvailableTextureMem(dev);
  CHECK("available_texture_mem_nonzero", v != 0);
  CHECK("evict_managed_resources", IDirect3DDevice9_EvictManagedResources(dev));
  CHECK("test_cooperative_level", IDirect3DDevice9_TestCooperativeLevel(dev));

  /* --- software vertex processing --- */
  CHECK("get_software_vp_on_software_device", IDirect3DDevice9_GetSoftwareVertexProcessing(dev));
  CHECK("set_software_vp_false_on_software_device", IDirect3DDevice9_SetSoftwareVertexProcessing(dev, FALSE));
  CHECK("get_software_vp_after_false", IDirect3DDevice9_GetSoftwareVertexProcessing(dev));
  IDirect3DDevice9_SetSoftwareVertexProcessing(dev, TRUE);
  CHECK("create_hardware_device", new_device(D3DCREATE_HARDWARE_VERTEXPROCESSING, &other));
  if (other) {
    CHECK("set_software_vp_true_on_hardware_device", IDirect3DDevice9_SetSoftwareVertexProcessing(other, TRUE));
    CHECK("get_software_vp_on_hardware_device", IDirect3DDevice9_GetSoftwareVertexProcessing(other));
    IDirect3DDevice9_Release(other);
    other = NULL;
  }
  CHECK("create_mixed_device", new_device(D3DCREATE_MIXED_VERTEXPROCESSING, &other));
  if (other) {
    CHECK("get_software_vp_on_mixed_device", IDirect3DDevice9_GetSoftwareVertexProcessing(other));
    CHECK("set_software_vp_true_on_mixed_device", IDirect3DDevice9_SetSoftwareVertexProcessing(other, TRUE));
    CHECK("get_software_vp_on_mixed_after_true", IDirect3DDevice9_GetSoftwareVertexProcessing(other));
    CHECK("set_software_vp_7_on_mixed_device", IDirect3DDevice9_SetSoftwareVertexProcessing(other, 7));
    CHECK("get_software_vp_on_mixed_after_7", IDirect3DDevice9_GetSoftwareVertexProcessing(other));
    IDirect3DDevice9_Release(other);
    other = NULL;
  }

  /* --- ValidateDevice --- */
  CHECK("validate_default", validate(&passes));
  CHECK("validate_default_passes", passes);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, 0);
  CHECK("validate_colorop_0", validate(&passes));
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, 27);
  CHECK("validate_colorop_27", validate(&passes));
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, 7);
  CHECK("validate_colorarg_7", validate(&passes));
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAOP, 0);
  CHECK("validate_alphaop_0", validate(&passes));
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_DISABLE);
  IDirect3DDevice9_SetTextureStageState(dev, 1, D3DTSS_COLOROP, D3DTOP_MODULATE);
  CHECK("validate_stage1_after_disabled_stage0", validate(&passes));
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
  IDirect3DDevice9_SetTextureStageState(dev, 1, D3DTSS_COLOROP, D3DTOP_DISABLE);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_BUMPENVMAP);
  CHECK("validate_bumpenvmap_stage0", validate(&passes));
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_MODULATE);
  IDirect3DDevice9_SetTextureStageState(dev, 7, D3DTSS_COLOROP, D3DTOP_MODULATE);
  CHECK("validate_stage7_enabled_alone", validate(&passes));
  IDirect3DDevice9_SetTextureStageState(dev, 7, D3DTSS_COLOROP, D3DTOP_DISABLE);
  if (SUCCEEDED(IDirect3DDevice9_CreateTexture(dev, 4, 4, 1, 0, D3DFMT_A32B32G32R32F, D3DPOOL_MANAGED, &tex, NULL))) {
    IDirect3DDevice9_SetTexture(dev, 0, (IDirect3DBaseTexture9 *)tex);
    IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    CHECK("validate_float_texture_linear", validate(&passes));
    IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
    IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
    CHECK("validate_float_texture_point", validate(&passes));
    IDirect3DDevice9_SetTexture(dev, 0, NULL);
    IDirect3DTexture9_Release(tex);
    tex = NULL;
  }
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
  CHECK("validate_null_passes", IDirect3DDevice9_ValidateDevice(dev, NULL));

  /* --- gamma, cursor, dialog box mode, clip status --- */
  memset(&ramp, 0, sizeof(ramp));
  IDirect3DDevice9_GetGammaRamp(dev, 0, &ramp);
  CHECK("gamma_default_red_1", ramp.red[1]);
  CHECK("gamma_default_red_255", ramp.red[255]);
  ramp.red[1] = 0x1234;
  IDirect3DDevice9_SetGammaRamp(dev, 0, D3DSGR_NO_CALIBRATION, &ramp);
  memset(&ramp, 0, sizeof(ramp));
  IDirect3DDevice9_GetGammaRamp(dev, 0, &ramp);
  CHECK("gamma_after_set_red_1", ramp.red[1]);
  CHECK("set_cursor_properties_null", IDirect3DDevice9_SetCursorProperties(dev, 0, 0, NULL));
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 32, 32, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, &surf, NULL);
  CHECK("set_cursor_properties_32", surf ? IDirect3DDevice9_SetCursorProperties(dev, 0, 0, surf) : E_FAIL);
  if (surf) { IDirect3DSurface9_Release(surf); surf = NULL; }
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 32, 32, D3DFMT_X8R8G8B8, D3DPOOL_SCRATCH, &surf, NULL);
  CHECK("set_cursor_properties_x8r8g8b8", surf ? IDirect3DDevice9_SetCursorProperties(dev, 0, 0, surf) : E_FAIL);
  if (surf) { IDirect3DSurface9_Release(surf); surf = NULL; }
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 24, 24, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, &surf, NULL);
  CHECK("set_cursor_properties_24", surf ? IDirect3DDevice9_SetCursorProperties(dev, 0, 0, surf) : E_FAIL);
  if (surf) { IDirect3DSurface9_Release(surf); surf = NULL; }
  CHECK("show_cursor_true", IDirect3DDevice9_ShowCursor(dev, TRUE));
  CHECK("show_cursor_false", IDirect3DDevice9_ShowCursor(dev, FALSE));
  CHECK("show_cursor_false_again", IDirect3DDevice9_ShowCursor(dev, FALSE));
  CHECK("set_dialog_box_mode_true", IDirect3DDevice9_SetDialogBoxMode(dev, TRUE));
  CHECK("set_dialog_box_mode_false", IDirect3DDevice9_SetDialogBoxMode(dev, FALSE));
  memset(&clip, 0x55, sizeof(clip));
  CHECK("get_clip_status", IDirect3DDevice9_GetClipStatus(dev, &clip));
  CHECK("clip_status_default_union", clip.ClipUnion);
  CHECK("clip_status_default_intersection", clip.ClipIntersection);
  clip.ClipUnion = 0x12; clip.ClipIntersection = 0x34;
  CHECK("set_clip_status", IDirect3DDevice9_SetClipStatus(dev, &clip));
  memset(&clip, 0, sizeof(clip));
  IDirect3DDevice9_GetClipStatus(dev, &clip);
  CHECK("clip_status_union_after_set", clip.ClipUnion);
  CHECK("clip_status_intersection_after_set", clip.ClipIntersection);
  CHECK("set_clip_status_null", IDirect3DDevice9_SetClipStatus(dev, NULL));

  /* --- front buffer --- */
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 64, 64, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &surf, NULL);
  CHECK("get_front_buffer_data_back_buffer_size", surf ? IDirect3DDevice9_GetFrontBufferData(dev, 0, surf) : E_FAIL);
  if (surf) { IDirect3DSurface9_Release(surf); surf = NULL; }
  IDirect3DDevice9_GetDisplayMode(dev, 0, &mode);
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, mode.Width, mode.Height, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &surf, NULL);
  CHECK("get_front_buffer_data_screen_size", surf ? IDirect3DDevice9_GetFrontBufferData(dev, 0, surf) : E_FAIL);
  CHECK("get_front_buffer_data_swap_chain_1", surf ? IDirect3DDevice9_GetFrontBufferData(dev, 1, surf) : E_FAIL);
  if (surf) { IDirect3DSurface9_Release(surf); surf = NULL; }
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, mode.Width, mode.Height, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &surf, NULL);
  CHECK("get_front_buffer_data_x8r8g8b8", surf ? IDirect3DDevice9_GetFrontBufferData(dev, 0, surf) : E_FAIL);
  if (surf) { IDirect3DSurface9_Release(surf); surf = NULL; }

  /* --- Reset --- */
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  {
    D3DLIGHT9 l = light_of(D3DLIGHT_DIRECTIONAL, 3.0f);
    IDirect3DDevice9_SetLight(dev, 2, &l);
  }
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ);
  CHECK("reset_same_size", reset(64, 64));
  CHECK("after_reset_lighting", rs(D3DRS_LIGHTING));
  CHECK("after_reset_zenable", rs(D3DRS_ZENABLE));
  CHECK("after_reset_light2", light_r(2));
  CHECK("after_reset_fvf", fvf());
  CHECK("after_reset_zfunc", rs(D3DRS_ZFUNC));
  CHECK("reset_32x16", reset(32, 16));
  CHECK("after_reset_back_buffer_width", bb_width());
  CHECK("after_reset_viewport_width", viewport_w());
  CHECK("begin_scene_then_reset", IDirect3DDevice9_BeginScene(dev));
  CHECK("reset_inside_scene", reset(64, 64));
  CHECK("end_scene_after_reset", IDirect3DDevice9_EndScene(dev));
  IDirect3DDevice9_CreateVertexBuffer(dev, 64, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, &vb, NULL);
  CHECK("reset_with_managed_vb", reset(64, 64));
  IDirect3DVertexBuffer9_Release(vb);
  IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &surf, NULL);
  CHECK("reset_with_systemmem_surface", reset(64, 64));
  if (surf) { IDirect3DSurface9_Release(surf); surf = NULL; }
  create_sb(D3DSBT_ALL);
  CHECK("reset_with_state_block", reset(64, 64));
  if (sb) { IDirect3DStateBlock9_Release(sb); sb = NULL; }
  CHECK("test_cooperative_level_after_state_block_reset", IDirect3DDevice9_TestCooperativeLevel(dev));
  reset(64, 64);
  IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_EVENT, &q);
  CHECK("reset_with_event_query", reset(64, 64));
  if (q) { IDirect3DQuery9_Release(q); q = NULL; }
  reset(64, 64);
  IDirect3DDevice9_CreateTexture(dev, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &tex, NULL);
  CHECK("reset_with_default_texture", reset(64, 64));
  CHECK("test_cooperative_level_after_failed_reset", IDirect3DDevice9_TestCooperativeLevel(dev));
  CHECK("set_render_state_after_failed_reset", IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, TRUE));
  CHECK("begin_scene_after_failed_reset", IDirect3DDevice9_BeginScene(dev));
  CHECK("end_scene_after_failed_reset", IDirect3DDevice9_EndScene(dev));
  CHECK("clear_after_failed_reset", IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET, 0, 1.0f, 0));
  CHECK("present_after_failed_reset", IDirect3DDevice9_Present(dev, NULL, NULL, NULL, NULL));
  if (tex) { IDirect3DTexture9_Release(tex); tex = NULL; }
  /* Wine crashes in a Reset after a failed one (reset_after_texture_released, not run): Windows succeeds. */
  /* Wine crashes in a Reset after a failed one: each failing Reset below runs on a device of its own. */
  IDirect3DDevice9_GetDirect3D(dev, &d3d);
  {
    static const char *names[] = {"reset_with_default_vb", "reset_with_default_surface", "reset_r5g6b5",
                                  "reset_with_back_buffer_held", "reset_null"};
    int k;
    /* Wine also crashes making the next device after that: only the first runs. */
    for (k = 0; k < 1; ++k) {
      IDirect3DDevice9 *saved = dev;
      IDirect3DResource9 *held = NULL;
      if (FAILED(new_device(D3DCREATE_SOFTWARE_VERTEXPROCESSING, &other))) continue;
      dev = other;
      if (k == 0) IDirect3DDevice9_CreateVertexBuffer(dev, 64, 0, D3DFVF_XYZ, D3DPOOL_DEFAULT, (IDirect3DVertexBuffer9 **)&held, NULL);
      if (k == 1) IDirect3DDevice9_CreateOffscreenPlainSurface(dev, 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, (IDirect3DSurface9 **)&held, NULL);
      if (k == 3) IDirect3DDevice9_GetBackBuffer(dev, 0, 0, D3DBACKBUFFER_TYPE_MONO, (IDirect3DSurface9 **)&held);
      if (k == 2) {
        D3DPRESENT_PARAMETERS pp = params(64, 64);
        pp.BackBufferFormat = D3DFMT_R5G6B5;
        CHECK(names[k], IDirect3DDevice9_Reset(dev, &pp));
      } else if (k == 4) {
        CHECK(names[k], IDirect3DDevice9_Reset(dev, NULL));
      } else {
        CHECK(names[k], reset(64, 64));
      }
      /* Wine crashes releasing a device whose Reset failed: it is left to the process's end. */
      dev = saved;
      other = NULL;
    }
  }
  fflush(stdout);
  ExitProcess(0);
}
