<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.zoomorph.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Zoomorph Studio</name>
  <name xml:lang="de">Zoomorph Studio</name>
  <name xml:lang="zh_CN">Zoomorph Studio</name>
  <summary>Merge a man-made object with an animal into one printable shape</summary>
  <summary xml:lang="de">Einen Gebrauchsgegenstand und ein Tier zu einer druckbaren Form verschmelzen</summary>
  <summary xml:lang="zh_CN">将人造物体与动物融合为一个可打印的造型</summary>
  <description>
    <p>
      Zoomorph is a workstation for computational zoomorphic design: it merges a base
      shape such as a chair, a mug or a lamp with an animal shape such as a horse or a
      dolphin into one new object that keeps the base's function, after Duncan et al.,
      "Zoomorphic Design" (SIGGRAPH 2015).
    </p>
    <ul>
      <li>An embedded default library of base and animal shapes, and import of OFF, OBJ, PLY, STL and glTF meshes</li>
      <li>Correspondence search and CMA-ES refinement of the placement and deformation</li>
      <li>Volumetric merge into one watertight mesh with a printability report</li>
      <li>Deformers and energy terms as plugins, with a public SDK for your own terms</li>
      <li>The zoomorph command line for batch work without a display</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.zoomorph.Studio.desktop</launchable>
  <provides>
    <binary>zoomorph-studio</binary>
    <binary>zoomorph</binary>
    <mediatype>application/x-zoomorph-project</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <developer_name>The Zoomorph developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First packaged release: command line, workstation, plugins and the plugin SDK.</p>
      </description>
    </release>
  </releases>
</component>
