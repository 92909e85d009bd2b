<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>LetterItem</name>
    <message>
        <location filename="../app/editor/letter_item.cpp" line="86"/>
        <source>Letter %1 of the word: %2%3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>LevelSetGrowth</name>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_growth.cpp" line="312"/>
        <source>Letters %1 and %2 start inside the same forced-cluster area; it goes to letter %1, which has the most of its outline inside, and the others grow from outside it (a documented correction).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_growth.cpp" line="415"/>
        <source>The forced-cluster curves leave letter %1 no pixel to grow from.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_growth.cpp" line="417"/>
        <source>Letter %1 has no free pixel under its outline; its cluster grows from the nearest free pixel to its seed instead (a documented correction).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../app/editor/main_window.cpp" line="113"/>
        <source>Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="114"/>
        <source>The document “%1” has unsaved changes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="116"/>
        <source>Do you want to save your changes?</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RegionPaths</name>
    <message>
        <location filename="../plugins/subdivide-levelset/region_paths.cpp" line="212"/>
        <source>Letter %1&apos;s subregion is too small to survive smoothing; its unsmoothed region is traced instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>StageJobs</name>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="23"/>
        <source>Auto place 1 letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="23"/>
        <source>Auto place %1 letters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="36"/>
        <source>Subdivide (no relaxation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="37"/>
        <source>Subdivide (1 step)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="37"/>
        <source>Subdivide (%1 steps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="45"/>
        <source>there is no photo to segment: use File › New from Photo first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="50"/>
        <source>draw at least one foreground and one background stroke first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="54"/>
        <source>the segmenter returned no mask of the photo&apos;s size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="58"/>
        <source>the segmentation found no object: add foreground strokes on it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="61"/>
        <source>Segment the photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="88"/>
        <source>Warp &amp; match 1 letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="88"/>
        <source>Warp &amp; match %1 letters</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::CanvasScene</name>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="298"/>
        <source>Forced cluster: the first letter to reach it takes all of it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="299"/>
        <source>Exclusion: no letter goes here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="352"/>
        <source>Drawn as plain ink: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="416"/>
        <source>&amp;Photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="417"/>
        <source>&amp;Container</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="418"/>
        <source>S&amp;trokes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="419"/>
        <source>C&amp;onstraint Curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="420"/>
        <source>&amp;Subregions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="421"/>
        <source>&amp;Warped Glyphs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="422"/>
        <source>&amp;Guide Curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="423"/>
        <source>&amp;Letters</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::ExportDialog</name>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="23"/>
        <source>Export Options</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="25"/>
        <source>Export to &lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="30"/>
        <source>Layers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="31"/>
        <source>&amp;Container</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="33"/>
        <source>&amp;Subregions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="35"/>
        <source>&amp;Glyphs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="42"/>
        <source>&amp;Transparent background</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="44"/>
        <source>No white page behind the drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="51"/>
        <source> ×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="52"/>
        <source>Output pixels per container pixel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="60"/>
        <source>&amp;Scale (PNG):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="64"/>
        <source>&amp;Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="119"/>
        <source>%1 × %2 pixels</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::LayersWidget</name>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="32"/>
        <source>Layer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="32"/>
        <source>Lock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="36"/>
        <source>Tick to show a layer; lock it to keep the canvas tools off it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="44"/>
        <source>Nothing on the canvas edits this layer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="72"/>
        <source>Locked: the canvas tools leave it alone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="72"/>
        <source>Unlocked</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::LettersWidget</name>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Typeface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Glyph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Shift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Δg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Δo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Δa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="57"/>
        <source>Δ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="58"/>
        <source>Shape: mean χ² distance of shape contexts (§3.4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="59"/>
        <source>Orientation: |θ|/π of the rigid fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="60"/>
        <source>Area: 1 − A_w/A_r</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="61"/>
        <source>Total cost αΔg + βΔo + γΔa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="76"/>
        <source>Double-click a candidate (or press Enter) to draw it instead</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="138"/>
        <source>not matched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="145"/>
        <source> (edited)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="185"/>
        <source>Warp and match (step 4) to see this letter&apos;s candidates.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="190"/>
        <source>Candidates for ‘%1’, cheapest first:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="196"/>
        <source>%1 ‘%2’, shift %3
Δg %4  Δo %5  Δa %6  Δ %7</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::MainWindow</name>
    <message>
        <location filename="../app/editor/main_window.cpp" line="94"/>
        <source>SVG (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="94"/>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="95"/>
        <source>PostScript (*.ps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="96"/>
        <source>Encapsulated PostScript (*.eps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="97"/>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="102"/>
        <source>Callipack projects (*.callipack)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="103"/>
        <source>All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="231"/>
        <source>&amp;New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="233"/>
        <source>Start a new project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="237"/>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="239"/>
        <source>Open a project file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="243"/>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="245"/>
        <source>Save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="249"/>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="251"/>
        <source>Save the project under a new name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="255"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="258"/>
        <source>Quit Callipack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="262"/>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="265"/>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="269"/>
        <source>Zoom &amp;In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="272"/>
        <source>Zoom &amp;Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="277"/>
        <source>&amp;Fit to Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="281"/>
        <source>&amp;Actual Size (100%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="299"/>
        <source>&amp;About Callipack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="315"/>
        <source>6 &amp;Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="316"/>
        <source>Export the drawing as SVG, PDF, PostScript, EPS or PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="317"/>
        <source>Export the drawing (Ctrl+E)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="320"/>
        <source>Auto &amp;Place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="321"/>
        <source>Spread the letters over the container in reading order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="323"/>
        <source>S&amp;tep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="324"/>
        <source>Subdivide the container with one relaxation step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="325"/>
        <source>Subdivide with one relaxation step (F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="327"/>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="328"/>
        <source>Subdivide, relaxing until the letters settle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="329"/>
        <source>Subdivide, relaxing until the letters settle (Shift+F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="331"/>
        <source>&amp;Warp &amp;&amp; Match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="332"/>
        <source>Warp and match the selected letters, or all when none is selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="333"/>
        <source>Warp and match the selected letters, or all (F7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="336"/>
        <source>Edit &amp;Nodes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="337"/>
        <source>Click a glyph or a subregion, then drag its nodes; editing a subregion re-matches its letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="339"/>
        <source>Edit the nodes of subregions and glyphs (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="340"/>
        <source>&amp;Move Letters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="341"/>
        <source>Drag letters to move them; Ctrl+wheel scales, Ctrl+Shift+wheel turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="342"/>
        <source>Move, scale and turn letters (V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="343"/>
        <source>&amp;Object Brush</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="344"/>
        <source>Paint over the object to extract (red strokes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="345"/>
        <source>Mark the object on the photo (F)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="346"/>
        <source>&amp;Background Brush</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="347"/>
        <source>Paint over the background around the object (blue strokes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="348"/>
        <source>Mark the background on the photo (B)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="349"/>
        <source>&amp;Cluster Lasso</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="350"/>
        <source>Draw round an area one letter must take whole (§3.2, forced cluster)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="351"/>
        <source>Force an area into one letter&apos;s subregion (C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="352"/>
        <source>E&amp;xclusion Lasso</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="353"/>
        <source>Draw round an area no letter may enter; it is drawn solid (§3.2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="354"/>
        <source>Keep letters out of an area (X)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="355"/>
        <source>&amp;Guide Curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="356"/>
        <source>Drag across a glyph along the direction its strokes should follow (§4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="357"/>
        <source>Steer the strokes of a glyph&apos;s style (G)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="358"/>
        <source>Clear Constraint C&amp;urves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="359"/>
        <source>Remove every forced-cluster and exclusion curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../app/editor/main_window.cpp" line="364"/>
        <source>Clear %n constraint curve(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="394"/>
        <source>&amp;Segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="395"/>
        <source>Extract the object the strokes mark from the photo (§3.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="396"/>
        <source>Segment the photo with the chosen method (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="398"/>
        <source>Re&amp;vert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="399"/>
        <source>Reload the saved file, dropping the unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="404"/>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="405"/>
        <source>Drop the unsaved changes and reload “%1”?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="411"/>
        <source>New from &amp;Photo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="412"/>
        <source>Start a project from a photo to segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="414"/>
        <source>New from Photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="415"/>
        <location filename="../app/editor/main_window.cpp" line="423"/>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.webp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="419"/>
        <source>New from &amp;Container Image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="420"/>
        <source>Start a project from a silhouette (dark or opaque inside)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="422"/>
        <source>New from Container Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="428"/>
        <source>About &amp;Plugins…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="434"/>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="438"/>
        <location filename="../app/editor/main_window.cpp" line="643"/>
        <location filename="../app/editor/main_window.cpp" line="752"/>
        <source>&lt;New document&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="440"/>
        <source>Stage Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="445"/>
        <source>Word &amp; Letters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="451"/>
        <source>Cannot Use This Candidate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="453"/>
        <source>Style</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="459"/>
        <source>Layers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="480"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="485"/>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="497"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="509"/>
        <source>Main Toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="520"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="522"/>
        <source>&amp;History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="526"/>
        <source>&amp;Stage Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="529"/>
        <source>&amp;Word &amp;&amp; Letters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="532"/>
        <source>St&amp;yle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="535"/>
        <source>Layers &amp;Dock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="538"/>
        <source>&amp;Toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="541"/>
        <source>&amp;Layers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="549"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="570"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="571"/>
        <source>Stop the running stage; the project stays as it was</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="593"/>
        <location filename="../app/editor/main_window.cpp" line="905"/>
        <location filename="../app/editor/main_window.cpp" line="1446"/>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="608"/>
        <source>%1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="613"/>
        <source>x %1, y %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="646"/>
        <source>New project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="654"/>
        <source>Open Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="670"/>
        <source>Cannot Open Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="671"/>
        <location filename="../app/editor/main_window.cpp" line="798"/>
        <source>Cannot open “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="678"/>
        <location filename="../app/editor/main_window.cpp" line="748"/>
        <location filename="../app/editor/main_window.cpp" line="801"/>
        <source>&lt;Opened %1&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="681"/>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="709"/>
        <source>Autosave failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="743"/>
        <source>Cannot Recover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="754"/>
        <source>Recover unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="760"/>
        <source>Recovered unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="769"/>
        <source>Callipack did not close normally. Unsaved changes to %1 from %2 were kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="770"/>
        <source>an untitled project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="774"/>
        <source>Recover Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="774"/>
        <source>Recover them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="798"/>
        <source>Cannot Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="803"/>
        <source>Reverted to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="842"/>
        <source>&amp;Clear Menu</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="882"/>
        <location filename="../app/editor/main_window.cpp" line="1316"/>
        <source>Cannot Open Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="907"/>
        <source>Save Project As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="923"/>
        <source>Cannot Save Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="924"/>
        <source>Cannot save “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="931"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="969"/>
        <source>About Callipack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="970"/>
        <source>&lt;h3&gt;Callipack %1&lt;/h3&gt;&lt;p&gt;An editor for calligraphic packings: the letters of a word, warped so that together they fill a shape.&lt;/p&gt;&lt;p&gt;After J. Xu and C. S. Kaplan, “Calligraphic Packing”, &lt;i&gt;Graphics Interface 2007&lt;/i&gt;.&lt;/p&gt;&lt;p&gt;Licensed under the GNU General Public License, version 3 or later.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1007"/>
        <source>Container</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1012"/>
        <source>Workflow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1024"/>
        <source>1 Container</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1031"/>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1032"/>
        <source>Brush size, in photo pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1038"/>
        <source>The segmentation method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1048"/>
        <source>σ </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1049"/>
        <source>Blur of the object mask before the threshold (§3.1), pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1053"/>
        <source>threshold </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1054"/>
        <source>Lower grows the container, higher shrinks it (128 keeps the mask&apos;s edge)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1066"/>
        <source>That would leave the container empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1081"/>
        <source>2 Letters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1085"/>
        <source>Word</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1086"/>
        <source>The word to pack; Enter sets it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1096"/>
        <source>3 Subdivide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1102"/>
        <source>4 Warp &amp; match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1106"/>
        <source>5 Style</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1109"/>
        <source>6 Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1112"/>
        <source>&amp;Stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1156"/>
        <source>no plugin &apos;%1&apos; is loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1163"/>
        <source>The settings of %1 are not valid: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1185"/>
        <source>Type a word to pack.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1187"/>
        <source>The text must be one word, without spaces.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1195"/>
        <source>Cannot Set the Word</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1200"/>
        <source>Now place the letters: drag them, or Auto Place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1209"/>
        <source>The project has no container yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1211"/>
        <source>Type a word first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1225"/>
        <source>Cannot Place the Letters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1245"/>
        <location filename="../app/editor/main_window.cpp" line="1253"/>
        <source>Cannot Subdivide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1267"/>
        <source>Cannot Warp and Match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1271"/>
        <source>The container is not subdivided yet: run step 3 first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1286"/>
        <source>Cannot Segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1290"/>
        <source>The Container layer is locked (Layers dock)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1296"/>
        <source>No segmentation plugin is loaded (see Help › About Plugins).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1323"/>
        <source>Cannot Use as Container</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1339"/>
        <source>New project from the container %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1340"/>
        <source>New project from the photo %1: mark the object (F) and the background (B), then Segment (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1389"/>
        <source>Canceling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1396"/>
        <source>Working… %p%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1408"/>
        <source>%p%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1423"/>
        <source>The project changed while “%1” ran; its result was discarded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1428"/>
        <source>Done: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1432"/>
        <source>Canceled; the project is unchanged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1450"/>
        <source>Export Drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1470"/>
        <source>Cannot Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1473"/>
        <source>There is nothing to export yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1482"/>
        <source>Cannot write “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1486"/>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::NodeEditTool</name>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="187"/>
        <source>The Warped Glyphs layer is locked (Layers dock)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="188"/>
        <source>The Subregions layer is locked (Layers dock)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="255"/>
        <source>Edit glyph ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="263"/>
        <source>Edit subregion of ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="268"/>
        <source>‘%1’ keeps its hand-edited glyph; Warp &amp; Match it to re-match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="279"/>
        <source>Re-matched ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="281"/>
        <source>‘%1’ was not re-matched: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::ParameterForm</name>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="70"/>
        <source>on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="70"/>
        <source>off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="88"/>
        <source>Default: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="89"/>
        <source>%1
Default: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="97"/>
        <source>This plugin has no settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="205"/>
        <source>Choose %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::PluginsDialog</name>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="18"/>
        <source>About Plugins</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../app/editor/plugins_dialog.cpp" line="25"/>
        <source>%n plugin(s) found, %1 loaded.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="30"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="30"/>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="30"/>
        <source>Path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="41"/>
        <source>loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="41"/>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::StageSettingsWidget</name>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="26"/>
        <source>Subdivide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="27"/>
        <source>Warp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="28"/>
        <source>Match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="29"/>
        <source>Style</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="30"/>
        <source>Segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="43"/>
        <source>The stage plugin whose settings the form shows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="48"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="53"/>
        <source>No stage plugin is loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="69"/>
        <source>Reset to Defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="71"/>
        <source>Drop this plugin&apos;s settings saved in the project</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::app::StyleWidget</name>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="31"/>
        <source>How the glyphs are drawn: the loaded style plugins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="53"/>
        <source>Reset Letter Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="55"/>
        <source>Drop these letters&apos; own values: they follow Stage Settings › Style again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="60"/>
        <source>Clear Guides</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="62"/>
        <source>Remove these letters&apos; guide curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../app/editor/style_widget.cpp" line="132"/>
        <source>%n letter(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="152"/>
        <source>No letters: type a word first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="154"/>
        <source>All letters (select letters on the canvas to style only those)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="156"/>
        <source>Selected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="175"/>
        <source>The style “%1” is not loaded; the letters draw as plain ink.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../app/editor/style_widget.cpp" line="190"/>
        <source>%n guide curve(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="212"/>
        <source>Draw %1 with %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="250"/>
        <source>Set %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="272"/>
        <source>Reset style settings of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="292"/>
        <source>Clear guide curves of %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::commands</name>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="46"/>
        <source>Open photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="57"/>
        <source>Set container</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="67"/>
        <source>Add foreground stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="68"/>
        <source>Add background stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="85"/>
        <source>Remove stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="106"/>
        <source>Change blur and threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="125"/>
        <source>Set word to “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="151"/>
        <source>Move letter ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="169"/>
        <source>Rotate letter ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="187"/>
        <source>Scale letter ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="199"/>
        <source>Add forced cluster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="200"/>
        <source>Add exclusion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="218"/>
        <source>Remove forced cluster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="219"/>
        <source>Remove exclusion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="240"/>
        <source>Edit subregion of ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="262"/>
        <source>Edit glyph of ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="276"/>
        <source>Use %1 ‘%2’ for ‘%3’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="298"/>
        <source>Style ‘%1’ with %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="317"/>
        <source>Set %1 of ‘%2’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="366"/>
        <source>Add guide curve to ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="386"/>
        <source>Remove guide curve from ‘%1’</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="409"/>
        <source>Change %1 settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="421"/>
        <source>Change candidate typefaces</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>callipack::subdivide::LevelSetSubdivider</name>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="91"/>
        <source>Parameter %1 must be a number, not &quot;%2&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="129"/>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="158"/>
        <source>The container is empty.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="132"/>
        <source>There are no letters to divide the container among.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="134"/>
        <source>%1 seeds were given for %2 letters; every letter needs exactly one seed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="139"/>
        <source>At most 65534 letters can be subdivided, not %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="155"/>
        <source>Preparing the container</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="160"/>
        <source>The exclusion curves cover the whole container.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="163"/>
        <source>The container has room for at most %1 letters of the %2 given (%3 usable pixels; each letter needs about %4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="177"/>
        <source>Letter %1 had no usable scale; it starts at 1 (a documented correction).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="188"/>
        <source>Letter %1&apos;s seed %2 is outside the container or inside an exclusion curve; it was moved to the nearest usable pixel %3 (a documented correction).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="192"/>
        <source>(not a number)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="200"/>
        <source>Growing clusters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="212"/>
        <source>Relaxation step %1 of at most %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="235"/>
        <source>%n container pixel(s) cannot be reached from any letter (a part of the container with no letter in it) and stay unassigned.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="240"/>
        <source>Tracing subregions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="251"/>
        <source>Subdivided</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/editor/main.cpp" line="31"/>
        <source>Calligraphic packing editor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="35"/>
        <source>A project file to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="40"/>
        <source>Save a picture of the window to &lt;file&gt; and quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="48"/>
        <source>Trigger these workflow actions in turn (comma-separated).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="55"/>
        <source>Take the screenshot while the last stage runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="61"/>
        <source>Recover the newest unsaved work a crash left, without asking.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
