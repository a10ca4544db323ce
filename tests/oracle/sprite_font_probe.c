/* ID3DXSprite and ID3DXFont on a real Direct3D 9 with D3DX (the oracle): the device states Begin sets
 * (read inside Begin/End and after End, for several flags), sprite draws dumped as PPM images, and
 * ID3DXFont::DrawText's return values and DT_CALCRECT rectangles, plus text draws dumped as images.
 * Prints "state <flags> <where> <name> <value>" lines, "<name> <value>" lines and "dump <name>" lines.
 * argv[1]: the Windows folder for the images. Built and run by tests/oracle/capture_sprite_font.py. */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;
static const char *folder;
static int W = 64, H = 64;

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

static void clear(DWORD colour) {
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, colour, 1.0f, 0);
  IDirect3DDevice9_BeginScene(dev);
}

#define RS(x) {#x, x}
static const struct { const char *name; DWORD value; } render_states[] = {
  RS(D3DRS_ZENABLE), RS(D3DRS_FILLMODE), RS(D3DRS_SHADEMODE), RS(D3DRS_ZWRITEENABLE), RS(D3DRS_ALPHATESTENABLE),
  RS(D3DRS_SRCBLEND), RS(D3DRS_DESTBLEND), RS(D3DRS_CULLMODE), RS(D3DRS_ZFUNC), RS(D3DRS_ALPHAREF),
  RS(D3DRS_ALPHAFUNC), RS(D3DRS_ALPHABLENDENABLE), RS(D3DRS_FOGENABLE), RS(D3DRS_SPECULARENABLE),
  RS(D3DRS_RANGEFOGENABLE), RS(D3DRS_STENCILENABLE), RS(D3DRS_WRAP0), RS(D3DRS_CLIPPING), RS(D3DRS_LIGHTING),
  RS(D3DRS_DIFFUSEMATERIALSOURCE), RS(D3DRS_VERTEXBLEND), RS(D3DRS_CLIPPLANEENABLE),
  RS(D3DRS_INDEXEDVERTEXBLENDENABLE), RS(D3DRS_COLORWRITEENABLE), RS(D3DRS_BLENDOP),
  RS(D3DRS_SCISSORTESTENABLE), RS(D3DRS_ENABLEADAPTIVETESSELLATION), RS(D3DRS_SRGBWRITEENABLE),
  RS(D3DRS_SEPARATEALPHABLENDENABLE), RS(D3DRS_TEXTUREFACTOR), RS(D3DRS_AMBIENT),
};
static const struct { const char *name; DWORD value; } stage_states[] = {
  RS(D3DTSS_COLOROP), RS(D3DTSS_COLORARG1), RS(D3DTSS_COLORARG2), RS(D3DTSS_ALPHAOP), RS(D3DTSS_ALPHAARG1),
  RS(D3DTSS_ALPHAARG2), RS(D3DTSS_TEXCOORDINDEX), RS(D3DTSS_TEXTURETRANSFORMFLAGS), RS(D3DTSS_RESULTARG),
};
static const struct { const char *name; DWORD value; } sampler_states[] = {
  RS(D3DSAMP_ADDRESSU), RS(D3DSAMP_ADDRESSV), RS(D3DSAMP_ADDRESSW), RS(D3DSAMP_MAGFILTER), RS(D3DSAMP_MINFILTER),
  RS(D3DSAMP_MIPFILTER), RS(D3DSAMP_MIPMAPLODBIAS), RS(D3DSAMP_MAXMIPLEVEL), RS(D3DSAMP_MAXANISOTROPY),
  RS(D3DSAMP_SRGBTEXTURE),
};
#define COUNT(a) (sizeof(a) / sizeof(a[0]))

/* Every probed state set to a value neither D3D9 nor D3DX uses for it (or a harmless one). */
static void marker_states(void) {
  unsigned i;
  for (i = 0; i < COUNT(render_states); i++) {
    DWORD s = render_states[i].value, v = 0;
    switch (s) {
      case D3DRS_FILLMODE: v = D3DFILL_WIREFRAME; break;
      case D3DRS_SHADEMODE: v = D3DSHADE_FLAT; break;
      case D3DRS_SRCBLEND: v = D3DBLEND_ONE; break;
      case D3DRS_DESTBLEND: v = D3DBLEND_ZERO; break;
      case D3DRS_CULLMODE: v = D3DCULL_CW; break;
      case D3DRS_ZFUNC: v = D3DCMP_ALWAYS; break;
      case D3DRS_ALPHAREF: v = 0x40; break;
      case D3DRS_ALPHAFUNC: v = D3DCMP_LESS; break;
      case D3DRS_DIFFUSEMATERIALSOURCE: v = D3DMCS_MATERIAL; break;
      case D3DRS_VERTEXBLEND: v = D3DVBF_1WEIGHTS; break;
      case D3DRS_CLIPPLANEENABLE: v = 1; break;
      case D3DRS_COLORWRITEENABLE: v = 7; break;
      case D3DRS_BLENDOP: v = D3DBLENDOP_SUBTRACT; break;
      case D3DRS_TEXTUREFACTOR: v = 0x12345678; break;
      case D3DRS_AMBIENT: v = 0x00102030; break;
      case D3DRS_WRAP0: v = D3DWRAP_U; break;
      case D3DRS_ZENABLE: v = D3DZB_FALSE; break;
      case D3DRS_ALPHABLENDENABLE: case D3DRS_ALPHATESTENABLE: case D3DRS_CLIPPING: v = 0; break;
      default: v = 1; break;  /* booleans: TRUE */
    }
    IDirect3DDevice9_SetRenderState(dev, s, v);
  }
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLOROP, D3DTOP_ADD);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG1, D3DTA_SPECULAR);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_COLORARG2, D3DTA_TFACTOR);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAOP, D3DTOP_ADD);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAARG1, D3DTA_SPECULAR);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_ALPHAARG2, D3DTA_TFACTOR);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_TEXCOORDINDEX, 1);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2);
  IDirect3DDevice9_SetTextureStageState(dev, 0, D3DTSS_RESULTARG, D3DTA_TEMP);
  IDirect3DDevice9_SetTextureStageState(dev, 1, D3DTSS_COLOROP, D3DTOP_ADD);
  IDirect3DDevice9_SetTextureStageState(dev, 1, D3DTSS_ALPHAOP, D3DTOP_ADD);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_ADDRESSU, D3DTADDRESS_MIRROR);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_ADDRESSV, D3DTADDRESS_MIRROR);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_ADDRESSW, D3DTADDRESS_MIRROR);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MIPMAPLODBIAS, 0x3f800000);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAXMIPLEVEL, 2);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAXANISOTROPY, 3);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_SRGBTEXTURE, 1);
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZ);
}

static void print_states(DWORD flags, const char *where) {
  unsigned i;
  DWORD v;
  D3DMATRIX m;
  IDirect3DBaseTexture9 *t = NULL;
  for (i = 0; i < COUNT(render_states); i++) {
    IDirect3DDevice9_GetRenderState(dev, render_states[i].value, &v);
    printf("state %lx %s %s %lx\n", flags, where, render_states[i].name, v);
  }
  for (i = 0; i < COUNT(stage_states); i++) {
    IDirect3DDevice9_GetTextureStageState(dev, 0, stage_states[i].value, &v);
    printf("state %lx %s 0:%s %lx\n", flags, where, stage_states[i].name, v);
    IDirect3DDevice9_GetTextureStageState(dev, 1, stage_states[i].value, &v);
    printf("state %lx %s 1:%s %lx\n", flags, where, stage_states[i].name, v);
  }
  for (i = 0; i < COUNT(sampler_states); i++) {
    IDirect3DDevice9_GetSamplerState(dev, 0, sampler_states[i].value, &v);
    printf("state %lx %s %s %lx\n", flags, where, sampler_states[i].name, v);
  }
  IDirect3DDevice9_GetFVF(dev, &v);
  printf("state %lx %s FVF %lx\n", flags, where, v);
  IDirect3DDevice9_GetTexture(dev, 0, &t);
  printf("state %lx %s TEXTURE0 %d\n", flags, where, t != NULL);
  if (t) IDirect3DBaseTexture9_Release(t);
  IDirect3DDevice9_GetTransform(dev, D3DTS_PROJECTION, &m);
  printf("state %lx %s PROJECTION %g %g %g %g %g %g %g %g %g %g %g %g %g %g %g %g\n", flags, where,
         m._11, m._12, m._13, m._14, m._21, m._22, m._23, m._24, m._31, m._32, m._33, m._34, m._41, m._42, m._43, m._44);
  IDirect3DDevice9_GetTransform(dev, D3DTS_WORLD, &m);
  printf("state %lx %s WORLD %g %g %g %g\n", flags, where, m._11, m._22, m._41, m._42);
  IDirect3DDevice9_GetTransform(dev, D3DTS_VIEW, &m);
  printf("state %lx %s VIEW %g %g %g %g\n", flags, where, m._11, m._22, m._41, m._42);
  fflush(stdout);
}

static IDirect3DTexture9 *make_texture(int w, int h, const DWORD *texels) {
  IDirect3DTexture9 *t;
  D3DLOCKED_RECT lr;
  int y;
  IDirect3DDevice9_CreateTexture(dev, w, h, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, NULL);
  IDirect3DTexture9_LockRect(t, 0, &lr, NULL, 0);
  for (y = 0; y < h; y++) memcpy((BYTE *)lr.pBits + lr.Pitch * y, texels + y * w, 4 * w);
  IDirect3DTexture9_UnlockRect(t, 0);
  return t;
}

static void errors(ID3DXSprite *sprite, IDirect3DTexture9 *tex) {
  D3DXVECTOR3 pos = {4, 4, 0};
  IDirect3DDevice9_BeginScene(dev);
  printf("draw_outside_begin %lx\n", (unsigned long)ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0xffffffff));
  printf("flush_outside_begin %lx\n", (unsigned long)ID3DXSprite_Flush(sprite));
  printf("end_outside_begin %lx\n", (unsigned long)ID3DXSprite_End(sprite));
  printf("begin %lx\n", (unsigned long)ID3DXSprite_Begin(sprite, 0));
  printf("begin_twice %lx\n", (unsigned long)ID3DXSprite_Begin(sprite, 0));
  printf("draw_null_texture %lx\n", (unsigned long)ID3DXSprite_Draw(sprite, NULL, NULL, NULL, &pos, 0xffffffff));
  printf("settransform_null %lx\n", (unsigned long)ID3DXSprite_SetTransform(sprite, NULL));
  printf("end %lx\n", (unsigned long)ID3DXSprite_End(sprite));
  IDirect3DDevice9_EndScene(dev);
  fflush(stdout);
}

static void states(ID3DXSprite *sprite, IDirect3DTexture9 *tex, DWORD flags) {
  D3DXVECTOR3 pos = {4, 4, 0};
  marker_states();
  IDirect3DDevice9_BeginScene(dev);
  printf("begin %lx %lx\n", flags, (unsigned long)ID3DXSprite_Begin(sprite, flags));
  print_states(flags, "begin");
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0xffffffff);
  ID3DXSprite_Flush(sprite);
  print_states(flags, "flush");
  printf("end %lx %lx\n", flags, (unsigned long)ID3DXSprite_End(sprite));
  print_states(flags, "end");
  IDirect3DDevice9_EndScene(dev);
}

/* 4x4 texels: distinct colours, column 3 half transparent, row 3 transparent. */
static const DWORD texels[16] = {
  0xffff0000, 0xff00ff00, 0xff0000ff, 0x80ffffff,
  0xffffff00, 0xff00ffff, 0xffff00ff, 0x80808080,
  0xff400000, 0xff004000, 0xff000040, 0x80ff8000,
  0x00ff0000, 0x0000ff00, 0x000000ff, 0x00ffffff,
};

static void point(void) {
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
  IDirect3DDevice9_SetSamplerState(dev, 0, D3DSAMP_MIPFILTER, D3DTEXF_NONE);
}

static void sprite_draws(ID3DXSprite *sprite, IDirect3DTexture9 *tex) {
  D3DXVECTOR3 pos, center;
  RECT src;
  D3DXMATRIX m, s, r, t;

  clear(0xff203040);
  ID3DXSprite_Begin(sprite, D3DXSPRITE_ALPHABLEND);
  pos.x = 10; pos.y = 12; pos.z = 0;
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0xffffffff);
  pos.x = 40.0f; pos.y = 3.0f;
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0x80ff8040);
  SetRect(&src, 1, 1, 3, 4);
  center.x = 1; center.y = 1; center.z = 0;
  pos.x = 30; pos.y = 30;
  ID3DXSprite_Draw(sprite, tex, &src, &center, &pos, 0xffffffff);
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, NULL, 0xff00ffff);
  ID3DXSprite_End(sprite);
  dump("sprite_basic");

  clear(0xff203040);
  ID3DXSprite_Begin(sprite, D3DXSPRITE_ALPHABLEND);
  point();
  D3DXMatrixScaling(&s, 3, 2, 1);
  D3DXMatrixTranslation(&t, 20, 8, 0);
  D3DXMatrixMultiply(&m, &s, &t);
  ID3DXSprite_SetTransform(sprite, &m);
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, NULL, 0xffffffff);
  D3DXMatrixRotationZ(&r, 3.14159265f / 2);
  D3DXMatrixTranslation(&t, 20, 40, 0);
  D3DXMatrixMultiply(&m, &r, &t);
  ID3DXSprite_SetTransform(sprite, &m);
  pos.x = 2; pos.y = 1; pos.z = 0;
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0xffffffff);
  ID3DXSprite_End(sprite);
  D3DXMatrixIdentity(&m);
  ID3DXSprite_SetTransform(sprite, &m);
  dump("sprite_transform");

  clear(0xff203040);
  ID3DXSprite_Begin(sprite, 0);
  pos.x = 10; pos.y = 10; pos.z = 0;
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0xffffffff);
  ID3DXSprite_End(sprite);
  dump("sprite_noblend");

  clear(0xff203040);
  ID3DXSprite_Begin(sprite, 0);
  point();
  pos.x = 10; pos.y = 10; pos.z = 0;
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0xffffffff);
  ID3DXSprite_End(sprite);
  dump("sprite_noblend_point");

  clear(0xff203040);
  ID3DXSprite_Begin(sprite, D3DXSPRITE_ALPHABLEND);
  point();
  pos.x = 10; pos.y = 12; pos.z = 0;
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0xffffffff);
  pos.x = 40.0f; pos.y = 3.0f;
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, &pos, 0x80ff8040);
  SetRect(&src, 1, 1, 3, 4);
  center.x = 1; center.y = 1; center.z = 0;
  pos.x = 30; pos.y = 30;
  ID3DXSprite_Draw(sprite, tex, &src, &center, &pos, 0xffffffff);
  ID3DXSprite_Draw(sprite, tex, NULL, NULL, NULL, 0xff00ffff);
  ID3DXSprite_End(sprite);
  dump("sprite_basic_point");
}

static void font_checks(void) {
  ID3DXFont *font;
  ID3DXSprite *sprite;
  D3DXFONT_DESCA desc;
  RECT rc;
  HRESULT hr;
  int i, h;
  static const struct { const char *name; DWORD format; } formats[] = {
    {"left_top", DT_LEFT | DT_TOP}, {"center", DT_CENTER}, {"right", DT_RIGHT},
    {"vcenter", DT_VCENTER | DT_SINGLELINE}, {"bottom", DT_BOTTOM | DT_SINGLELINE},
    {"center_vcenter", DT_CENTER | DT_VCENTER | DT_SINGLELINE}, {"noclip", DT_NOCLIP},
    {"wordbreak", DT_WORDBREAK}, {"singleline", DT_SINGLELINE},
  };
  hr = D3DXCreateFontA(dev, 16, 0, FW_NORMAL, 1, FALSE, DEFAULT_CHARSET, OUT_DEFAULT_PRECIS, DEFAULT_QUALITY,
                       DEFAULT_PITCH | FF_DONTCARE, "Arial", &font);
  printf("createfont %lx\n", (unsigned long)hr);
  if (FAILED(hr)) return;
  ID3DXFont_GetDescA(font, &desc);
  printf("desc %d %u %u %u %d %u %u %u %u %s\n", desc.Height, desc.Width, desc.Weight, desc.MipLevels, desc.Italic,
         desc.CharSet, desc.OutputPrecision, desc.Quality, desc.PitchAndFamily, desc.FaceName);
  hr = D3DXCreateFontA(dev, 0, 0, 0, 0, 0, 0, 0, 0, 0, "", &font);
  printf("createfont_zero %lx\n", (unsigned long)hr);
  ID3DXFont_GetDescA(font, &desc);
  printf("desc_zero %d %u %u %u %d %u %u %u %u %s\n", desc.Height, desc.Width, desc.Weight, desc.MipLevels,
         desc.Italic, desc.CharSet, desc.OutputPrecision, desc.Quality, desc.PitchAndFamily, desc.FaceName);
  D3DXCreateFontA(dev, 16, 0, FW_NORMAL, 1, FALSE, DEFAULT_CHARSET, OUT_DEFAULT_PRECIS, DEFAULT_QUALITY,
                  DEFAULT_PITCH | FF_DONTCARE, "Arial", &font);

  for (i = 0; i < (int)COUNT(formats); i++) {
    SetRect(&rc, 4, 8, 60, 56);
    h = ID3DXFont_DrawTextA(font, NULL, "Hi g", -1, &rc, formats[i].format | DT_CALCRECT, 0xffffffff);
    printf("calcrect_%s %d %ld %ld %ld %ld\n", formats[i].name, h, rc.left, rc.top, rc.right, rc.bottom);
  }
  SetRect(&rc, 4, 8, 40, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "one two three", -1, &rc, DT_WORDBREAK | DT_CALCRECT, 0xffffffff);
  printf("calcrect_wrap %d %ld %ld %ld %ld\n", h, rc.left, rc.top, rc.right, rc.bottom);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "a\nb", -1, &rc, DT_CALCRECT, 0xffffffff);
  printf("calcrect_newline %d %ld %ld %ld %ld\n", h, rc.left, rc.top, rc.right, rc.bottom);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "a\nb", -1, &rc, DT_VCENTER | DT_CALCRECT, 0xffffffff);
  printf("calcrect_vcenter_multiline %d %ld %ld %ld %ld\n", h, rc.left, rc.top, rc.right, rc.bottom);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "a\nb", -1, &rc, DT_SINGLELINE | DT_CALCRECT, 0xffffffff);
  printf("calcrect_singleline_newline %d %ld %ld %ld %ld\n", h, rc.left, rc.top, rc.right, rc.bottom);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "Hi g", 0, &rc, DT_CALCRECT, 0xffffffff);
  printf("calcrect_count0 %d %ld %ld %ld %ld\n", h, rc.left, rc.top, rc.right, rc.bottom);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "Hi g", 2, &rc, DT_CALCRECT, 0xffffffff);
  printf("calcrect_count2 %d %ld %ld %ld %ld\n", h, rc.left, rc.top, rc.right, rc.bottom);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "", -1, &rc, DT_CALCRECT, 0xffffffff);
  printf("calcrect_empty %d %ld %ld %ld %ld\n", h, rc.left, rc.top, rc.right, rc.bottom);

  for (i = 0; i < (int)COUNT(formats); i++) {
    clear(0xff000000);
    SetRect(&rc, 4, 8, 60, 56);
    h = ID3DXFont_DrawTextA(font, NULL, "Hi g", -1, &rc, formats[i].format, 0xffffffff);
    printf("draw_%s %d\n", formats[i].name, h);
    char name[64];
    snprintf(name, sizeof(name), "font_%s", formats[i].name);
    dump(name);
  }
  clear(0xff0000ff);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, NULL, "Hi g", -1, &rc, DT_LEFT, 0x80ff0000);
  printf("draw_halfred %d\n", h);
  dump("font_halfred");
  D3DXCreateSprite(dev, &sprite);
  clear(0xff000000);
  ID3DXSprite_Begin(sprite, D3DXSPRITE_ALPHABLEND);
  SetRect(&rc, 4, 8, 60, 56);
  h = ID3DXFont_DrawTextA(font, sprite, "Hi g", -1, &rc, DT_LEFT, 0xff00ff00);
  printf("draw_sprite %d\n", h);
  ID3DXSprite_End(sprite);
  dump("font_sprite");
  ID3DXSprite_Release(sprite);
  ID3DXFont_Release(font);
}

int main(int argc, char **argv) {
  D3DPRESENT_PARAMETERS pp;
  HWND window;
  WNDCLASSA wc;
  ID3DXSprite *sprite;
  IDirect3DTexture9 *tex;
  DWORD flags[] = {0, D3DXSPRITE_ALPHABLEND, D3DXSPRITE_DONOTSAVESTATE | D3DXSPRITE_ALPHABLEND,
                   D3DXSPRITE_DONOTMODIFY_RENDERSTATE, D3DXSPRITE_OBJECTSPACE, D3DXSPRITE_BILLBOARD};
  unsigned i;
  folder = argc > 1 ? argv[1] : ".";
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "sprite_font";
  RegisterClassA(&wc);
  window = CreateWindowA("sprite_font", "sprite_font", WS_OVERLAPPEDWINDOW, 0, 0, W, H, 0, 0, 0, 0);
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
  if (FAILED(IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev)))
    return 1;
  printf("createsprite %lx\n", (unsigned long)D3DXCreateSprite(dev, &sprite));
  tex = make_texture(4, 4, texels);
  errors(sprite, tex);
  for (i = 0; i < COUNT(flags); i++) states(sprite, tex, flags[i]);
  /* the default states, for the tests' reset */
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  ID3DXSprite_Release(sprite);
  IDirect3DDevice9_Release(dev);
  IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
  D3DXCreateSprite(dev, &sprite);
  tex = make_texture(4, 4, texels);
  sprite_draws(sprite, tex);
  ID3DXSprite_Release(sprite);
  font_checks();
  return 0;
}
