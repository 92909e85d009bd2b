<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright the Callipack developers -->
<component type="desktop-application">
  <id>org.callipack.Callipack</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Callipack</name>
  <summary>Pack the letters of a word into a shape</summary>
  <developer_name>The Callipack developers</developer_name>
  <description>
    <p>
      Callipack makes calligraphic packings: the letters of a word, warped and fitted together
      so that they fill a shape, as in Xu and Kaplan's "Calligraphic Packing" (Graphics
      Interface 2007). The editor walks through the paper's steps, and every step can be
      adjusted by hand and undone.
    </p>
    <ul>
      <li>Extract the container shape from a photo with a few brush strokes, or open a black and white silhouette</li>
      <li>Place the letters of a word and divide the container among them</li>
      <li>Warp every letter to its region and choose the best fitting glyph from several typefaces</li>
      <li>Edit the letters' outlines node by node and export the result to SVG, PDF, PostScript or PNG</li>
      <li>Run the same stages in batch with the callipack-cli command line program</li>
    </ul>
    <p>
      Segmentation, subdivision, warping, matching and rendering styles are plugins, and new
      ones can be built against the installed SDK.
    </p>
  </description>
  <launchable type="desktop-id">org.callipack.Callipack.desktop</launchable>
  <url type="homepage">https://callipack.invalid</url>
  <url type="help">https://callipack.invalid/user-guide.html</url>
  <screenshots>
    <screenshot type="default">
      <caption>The bundled sample: the word "elephant" packed into an elephant</caption>
      <image type="source" width="960" height="640">https://callipack.invalid/images/guide-0-sample.png</image>
    </screenshot>
    <screenshot>
      <caption>Extracting the container from a photo with object and background strokes</caption>
      <image type="source" width="960" height="640">https://callipack.invalid/images/guide-2-segmented.png</image>
    </screenshot>
    <screenshot>
      <caption>The container divided among the letters</caption>
      <image type="source" width="960" height="640">https://callipack.invalid/images/guide-3-subdivided.png</image>
    </screenshot>
    <screenshot>
      <caption>The letters warped and matched to the typefaces that fit best</caption>
      <image type="source" width="960" height="640">https://callipack.invalid/images/guide-4-packed.png</image>
    </screenshot>
  </screenshots>
  <provides>
    <binary>callipack</binary>
    <binary>callipack-cli</binary>
    <mediatype>application/x-callipack</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>VectorGraphics</category>
  </categories>
  <keywords>
    <keyword>calligram</keyword>
    <keyword>calligraphy</keyword>
    <keyword>lettering</keyword>
    <keyword>typography</keyword>
  </keywords>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>The first release: the editor, the command line program and the stage plugins.</p>
      </description>
    </release>
  </releases>
</component>
