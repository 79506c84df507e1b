<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>AcceptSuggestionCommand</name>
    <message>
        <source>Accept the suggested annotation of %1</source>
        <translation>接受 %1 的建议标注</translation>
    </message>
    <message>
        <source>Discard the suggested annotation of %1</source>
        <translation>放弃 %1 的建议标注</translation>
    </message>
</context>
<context>
    <name>AddShapeCommand</name>
    <message>
        <source>Open %1</source>
        <translation>打开 %1</translation>
    </message>
</context>
<context>
    <name>AnimalsPanel</name>
    <message>
        <source>Several animals (Fig. 19a)</source>
        <translation>多个动物（图 19a）</translation>
    </message>
    <message>
        <source>Further animals are designed after the animal, one after the other, each against the base as the earlier ones left it.</source>
        <translation>其他动物在该动物之后依次设计，每个都针对前面动物留下的基础形状。</translation>
    </message>
    <message>
        <source>The animals designed after the document&apos;s animal, in this order</source>
        <translation>在文档动物之后设计的动物，按此顺序</translation>
    </message>
    <message>
        <source>Add animal…</source>
        <translation>添加动物…</translation>
    </message>
    <message>
        <source>Add a further animal from the project or the default library</source>
        <translation>从项目或默认库中添加另一个动物</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <source>Remove the selected further animal from the design</source>
        <translation>从设计中移除所选的其他动物</translation>
    </message>
    <message>
        <source>no such shape in the project</source>
        <translation>项目中没有此形状</translation>
    </message>
    <message>
        <source>%1 has no deformer (it is not an animal)</source>
        <translation>%1 没有变形器（它不是动物）</translation>
    </message>
    <message>
        <source>%1 is the design&apos;s animal already</source>
        <translation>%1 已经是设计中的动物</translation>
    </message>
    <message>
        <source>%1 is in the list already</source>
        <translation>%1 已在列表中</translation>
    </message>
    <message>
        <source>Add animal: %1.</source>
        <translation>添加动物：%1。</translation>
    </message>
    <message>
        <source>Add animal %1</source>
        <translation>添加动物 %1</translation>
    </message>
    <message>
        <source>Add animal: %1</source>
        <translation>添加动物：%1</translation>
    </message>
    <message>
        <source>Add animal: %1 is not an animal.</source>
        <translation>添加动物：%1 不是动物。</translation>
    </message>
    <message>
        <source>Remove animal %1</source>
        <translation>移除动物 %1</translation>
    </message>
    <message>
        <source>%1 (in the project)</source>
        <translation>%1（在项目中）</translation>
    </message>
    <message>
        <source>From the library</source>
        <translation>来自库</translation>
    </message>
    <message>
        <source>No other animal available</source>
        <translation>没有其他可用的动物</translation>
    </message>
    <message>
        <source>%1 (closed: skipped)</source>
        <translation>%1（已关闭：跳过）</translation>
    </message>
    <message>
        <source>The result has one animal (%1).</source>
        <translation>结果包含一个动物（%1）。</translation>
    </message>
    <message>
        <source>%1. %2: E %3 → %4 after %5 generations; %6</source>
        <translation>%1. %2：E %3 → %4，经过 %5 代；%6</translation>
    </message>
    <message numerus="yes">
        <source>The result has %n animal(s):</source>
        <translation>
            <numerusform>结果包含 %n 个动物：</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>DesignDock</name>
    <message>
        <source>Design</source>
        <translation>设计</translation>
    </message>
    <message>
        <source>Energy weights w (Eq. 2)</source>
        <translation>能量权重 w（式 2）</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>评估</translation>
    </message>
    <message>
        <source>Faces of the decimated proxies the energy is computed on (both shapes)</source>
        <translation>用于计算能量的简化代理网格的面数（两个形状）</translation>
    </message>
    <message>
        <source>Proxy faces:</source>
        <translation>代理面数：</translation>
    </message>
    <message>
        <source>Evaluate energy</source>
        <translation>评估能量</translation>
    </message>
    <message>
        <source>Compute every energy term for the animal at rest on the base (Ctrl+E)</source>
        <translation>计算动物以静止姿态置于基座上时的每个能量项（Ctrl+E）</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>能量项</translation>
    </message>
    <message>
        <source>E_t</source>
        <translation>E_t</translation>
    </message>
    <message>
        <source>w</source>
        <translation>w</translation>
    </message>
    <message>
        <source>w · E_t</source>
        <translation>w · E_t</translation>
    </message>
    <message>
        <source>Design (search, refine, merge)</source>
        <translation>设计（搜索、优化、融合）</translation>
    </message>
    <message>
        <source>CMA-ES refinement generations at most (it also stops when the energy stalls)</source>
        <translation>CMA-ES 优化的最大代数（能量停滞时也会停止）</translation>
    </message>
    <message>
        <source>Generations:</source>
        <translation>代数：</translation>
    </message>
    <message>
        <source>Random seed of the refinement: the same seed gives the same design</source>
        <translation>优化的随机种子：相同的种子得到相同的设计</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>种子：</translation>
    </message>
    <message>
        <source>Run design</source>
        <translation>运行设计</translation>
    </message>
    <message>
        <source>Search a placement, refine it and merge the animal into the base (Ctrl+R)</source>
        <translation>搜索摆放位置，优化后将动物融合进基座（Ctrl+R）</translation>
    </message>
    <message>
        <source>Choose a base and an animal in the Library to evaluate the energy.</source>
        <translation>请在形状库中选择一个基座和一个动物以评估能量。</translation>
    </message>
    <message>
        <source>Ready: %1 and %2.</source>
        <translation>就绪：%1 和 %2。</translation>
    </message>
    <message>
        <source>Choose a base and an animal first.</source>
        <translation>请先选择一个基座和一个动物。</translation>
    </message>
    <message>
        <source>Evaluate energy: choose a base and an animal first.</source>
        <translation>评估能量：请先选择一个基座和一个动物。</translation>
    </message>
    <message>
        <source>%1 + %2</source>
        <translation>%1 + %2</translation>
    </message>
    <message>
        <source>Evaluating %1 + %2…</source>
        <translation>正在评估 %1 + %2…</translation>
    </message>
    <message>
        <source>Run design: choose a base and an animal first.</source>
        <translation>运行设计：请先选择一个基座和一个动物。</translation>
    </message>
    <message>
        <source>Designing %1 + %2…</source>
        <translation>正在设计 %1 + %2…</translation>
    </message>
    <message>
        <source>Plugin: %1</source>
        <translation>插件：%1</translation>
    </message>
    <message>
        <source>Design cancelled; nothing was changed.</source>
        <translation>设计已取消；未作任何更改。</translation>
    </message>
    <message>
        <source>Design cancelled.</source>
        <translation>设计已取消。</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <source>Design failed: %1</source>
        <translation>设计失败：%1</translation>
    </message>
    <message>
        <source>The design could not be made:
%1</source>
        <translation>无法完成设计：
%1</translation>
    </message>
    <message>
        <source>Designed %1 + %2 in %3 s: E %4 → %5 after %6 generations; %7 faces.</source>
        <translation>已在 %3 秒内完成 %1 + %2 的设计：E %4 → %5（%6 代后）；%7 个面。</translation>
    </message>
    <message>
        <source>Result: %1</source>
        <translation>结果：%1</translation>
    </message>
    <message>
        <source>No design yet: press Run design.</source>
        <translation>尚无设计：请点击“运行设计”。</translation>
    </message>
    <message>
        <source>Choose a base and an animal in the Library.</source>
        <translation>请在形状库中选择一个基座和一个动物。</translation>
    </message>
    <message>
        <source>Result: %1 + %2, %3 faces; E(φ, w) %4 after the search, %5 after %6 generations (seed %7).</source>
        <translation>结果：%1 + %2，%3 个面；搜索后 E(φ, w) 为 %4，%6 代后为 %5（种子 %7）。</translation>
    </message>
    <message>
        <source>Printable (closed, manifold, one piece).</source>
        <translation>可打印（封闭、流形、单一整体）。</translation>
    </message>
    <message>
        <source>Printability: %1.</source>
        <translation>可打印性：%1。</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Energy evaluation cancelled.</source>
        <translation>能量评估已取消。</translation>
    </message>
    <message>
        <source>Energy evaluation failed: %1</source>
        <translation>能量评估失败：%1</translation>
    </message>
    <message>
        <source>The energy could not be evaluated:
%1</source>
        <translation>无法评估能量：
%1</translation>
    </message>
    <message>
        <source>Energy evaluated in %1 s: total %2</source>
        <translation>能量已在 %1 秒内评估：总计 %2</translation>
    </message>
    <message>
        <source>Some energy terms were disabled because their plugin failed: %1</source>
        <translation>部分能量项因其插件出错而被禁用：%1</translation>
    </message>
    <message>
        <source>disabled</source>
        <translation>已禁用</translation>
    </message>
    <message>
        <source>Total E(φ, w)</source>
        <translation>总计 E(φ, w)</translation>
    </message>
    <message>
        <source>%1, animal at rest: E(φ, w) = %2 (evaluated in %3 s).</source>
        <translation>%1，动物处于静止姿态：E(φ, w) = %2（用时 %3 秒）。</translation>
    </message>
    <message>
        <source>%1 of %2 animal proxy vertices lie in restricted zones (magenta in the view).</source>
        <translation>动物代理网格的 %2 个顶点中有 %1 个位于受限区域（视图中为洋红色）。</translation>
    </message>
    <message>
        <source>Re-selection from the cached search (Sec. 8)</source>
        <translation>从缓存的搜索结果中重新选择（第 8 节）</translation>
    </message>
    <message>
        <source>Refine from this</source>
        <translation>从此处细化</translation>
    </message>
    <message>
        <source>Refine the selected correspondence with the current weights and merge it (Ctrl+Shift+F)</source>
        <translation>使用当前权重细化所选对应关系并合并（Ctrl+Shift+F）</translation>
    </message>
    <message>
        <source>Base-shape control (Sec. 8)</source>
        <translation>基础形状控制（第 8 节）</translation>
    </message>
    <message>
        <source>Base stiffness (w_df^b)</source>
        <translation>基础刚度（w_df^b）</translation>
    </message>
    <message>
        <source>After a design: how strongly the base keeps its proportions. Moving it re-fits only the base&apos;s part scales, the animal following, and shows the result live</source>
        <translation>设计完成后：基础形状保持其比例的程度。移动滑块只重新拟合基础各部件的缩放，动物随之变化，并实时显示结果</translation>
    </message>
    <message>
        <source>Merge this shape</source>
        <translation>合并此形状</translation>
    </message>
    <message>
        <source>Merge the animal into the controlled base shape as a new result (Ctrl+Shift+M)</source>
        <translation>将动物与受控的基础形状合并为新结果（Ctrl+Shift+M）</translation>
    </message>
    <message>
        <source>Base segment removals (Sec. 7.3)</source>
        <translation>移除基础分段（第 7.3 节）</translation>
    </message>
    <message>
        <source>Remove covered base segments automatically</source>
        <translation>自动移除被覆盖的基础分段</translation>
    </message>
    <message>
        <source>Remove a base segment when the animal segment on it covers it, no gash is revealed and its neighbours are overlapped; every decision is written to the Log</source>
        <translation>当对应的动物分段覆盖基础分段、不会露出切口且与其相邻分段重叠时，移除该基础分段；每个决定都会写入日志</translation>
    </message>
    <message>
        <source>Always remove these base segments:</source>
        <translation>始终移除以下基础分段：</translation>
    </message>
    <message>
        <source>Checked segments of the base are cut away by the next merge</source>
        <translation>下次合并时将切除勾选的基础分段</translation>
    </message>
    <message>
        <source>The cached search is not stored in project files: run the design again to re-select with new weights.</source>
        <translation>缓存的搜索结果不会保存在项目文件中：请重新运行设计，以便用新权重重新选择。</translation>
    </message>
    <message>
        <source>After a design, moving a weight shows here which correspondence the new weights select, without searching again.</source>
        <translation>设计完成后，移动权重会在此显示新权重所选的对应关系，无需重新搜索。</translation>
    </message>
    <message>
        <source>No feasible node of the cached search under these weights.</source>
        <translation>在这些权重下，缓存的搜索中没有可行节点。</translation>
    </message>
    <message>
        <source>Node %1 of %2 — correspondence: %3, E = %4</source>
        <translation>节点 %1 / %2 — 对应关系：%3，E = %4</translation>
    </message>
    <message>
        <source>(the node the current result was refined from)</source>
        <translation>（当前结果由此节点细化而来）</translation>
    </message>
    <message>
        <source>(differs from the current result&apos;s node %1)</source>
        <translation>（与当前结果的节点 %1 不同）</translation>
    </message>
    <message>
        <source>Move the slider to re-fit the base&apos;s proportions live.</source>
        <translation>移动滑块以实时重新拟合基础形状的比例。</translation>
    </message>
    <message>
        <source>Available after a design (not after reopening a project).</source>
        <translation>设计完成后可用（重新打开项目后不可用）。</translation>
    </message>
    <message>
        <source>Busy: another computation uses the plugins; try again when it has finished.</source>
        <translation>忙碌：另一项计算正在使用插件；请在其完成后重试。</translation>
    </message>
    <message>
        <source>Base-shape control failed: %1</source>
        <translation>基础形状控制失败：%1</translation>
    </message>
    <message>
        <source>w_df^b = %1: deformation energy %2 after %3 steps (%4 ms); base part scales %5 – %6.</source>
        <translation>w_df^b = %1：经过 %3 步（%4 毫秒）后变形能量为 %2；基础部件缩放 %5 – %6。</translation>
    </message>
    <message>
        <source>segment %1</source>
        <translation>分段 %1</translation>
    </message>
    <message>
        <source>Refining %1 + %2 from search node %3 (%4)…</source>
        <translation>正在从搜索节点 %3（%4）细化 %1 + %2…</translation>
    </message>
    <message>
        <source>Merging %1 + %2 with the controlled base shape (w_df^b = %3)…</source>
        <translation>正在将 %1 + %2 与受控的基础形状合并（w_df^b = %3）…</translation>
    </message>
    <message>
        <source>Merge: %1</source>
        <translation>合并：%1</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Pause the running design after the current batch, or resume it from there (F8)</source>
        <translation>在当前批次之后暂停正在运行的设计，或从该处继续（F8）</translation>
    </message>
    <message>
        <source>&amp;Pause Design</source>
        <translation>暂停设计(&amp;P)</translation>
    </message>
    <message>
        <source>F8</source>
        <translation>F8</translation>
    </message>
    <message>
        <source>Pause the running search or refinement; press again to resume from the same state</source>
        <translation>暂停正在运行的搜索或优化；再次按下可从同一状态继续</translation>
    </message>
    <message>
        <source>Pose &amp;Handles</source>
        <translation>姿态控制点(&amp;H)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>Show the animal&apos;s handles over the result; drag one to pin it in the view plane</source>
        <translation>在结果上显示动物的控制点；拖动一个可将其固定在视图平面中</translation>
    </message>
    <message>
        <source>Refine from This &amp;Pose</source>
        <translation>从此姿态优化(&amp;P)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Refine the result with the pinned handles held where you dropped them, and merge</source>
        <translation>在固定的控制点保持在放置位置的情况下优化结果，然后合并</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>&amp;Resume Design</source>
        <translation>继续设计(&amp;R)</translation>
    </message>
    <message>
        <source>Paused — Resume (F8) continues from here; Cancel stops.</source>
        <translation>已暂停 — 继续（F8）从此处继续；取消则停止。</translation>
    </message>
    <message>
        <source>Resuming…</source>
        <translation>正在继续…</translation>
    </message>
    <message>
        <source>Design paused.</source>
        <translation>设计已暂停。</translation>
    </message>
    <message>
        <source>Design resumed.</source>
        <translation>设计已继续。</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>The pinned handles belong to another base or animal: this run ignores them.</source>
        <translation>固定的控制点属于另一个基础形状或动物：本次运行将忽略它们。</translation>
    </message>
    <message>
        <source>Further animal %1 is no longer in the project: skipped.</source>
        <translation>其他动物 %1 已不在项目中：已跳过。</translation>
    </message>
    <message numerus="yes">
        <source>Refining %1 + %2 from the pose (%n pinned handle(s))…</source>
        <translation>
            <numerusform>正在从姿态优化 %1 + %2（%n 个固定控制点）…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>(and %n further animal(s))</source>
        <translation>
            <numerusform>（以及另外 %n 个动物）</numerusform>
        </translation>
    </message>
    <message>
        <source>Animal %1: E %2 → %3 (%4)</source>
        <translation>动物 %1：E %2 → %3（%4）</translation>
    </message>
    <message>
        <source>Use %1 in the design (on by default)</source>
        <translation>在设计中使用 %1（默认开启）</translation>
    </message>
    <message>
        <source>Use %1 in the design (off by default)</source>
        <translation>在设计中使用 %1（默认关闭）</translation>
    </message>
    <message>
        <source>Term parameters</source>
        <translation>能量项参数</translation>
    </message>
    <message>
        <source>The parameters each energy term declares; a changed value applies to the next evaluation or design</source>
        <translation>各能量项声明的参数；修改后的值在下一次评估或设计时生效</translation>
    </message>
    <message>
        <source>Let placements without a correspondence compete</source>
        <translation>让无对应关系的放置参与竞争</translation>
    </message>
    <message>
        <source>Off: the search picks the best correspondence and uses the rest poses and rigid placements only when no correspondence is feasible (Sec. 7.1). On: they compete on energy alone, which often leaves the animal beside or inside the base</source>
        <translation>关闭：搜索选择最佳对应关系，仅当没有可行的对应关系时才使用静止姿态和刚性放置（第 7.1 节）。开启：它们仅按能量竞争，这常使动物位于基座旁边或内部</translation>
    </message>
    <message>
        <source>Check at least one energy term.</source>
        <translation>请至少勾选一个能量项。</translation>
    </message>
    <message>
        <source>Quality: %1</source>
        <translation>质量：%1</translation>
    </message>
    <message>
        <source>Quality: %1.</source>
        <translation>质量：%1。</translation>
    </message>
</context>
<context>
    <name>DesignSession</name>
    <message>
        <source>rigid placement (no segment pairs)</source>
        <translation>刚性放置（无分段配对）</translation>
    </message>
    <message>
        <source>no segment pairs, turn %1×90°</source>
        <translation>无分段配对，旋转 %1×90°</translation>
    </message>
</context>
<context>
    <name>EnergyPlot</name>
    <message>
        <source>No refinement yet</source>
        <translation>尚未优化</translation>
    </message>
    <message>
        <source>generation (1 – %1), best E(φ, w)</source>
        <translation>代数（1 – %1），最佳 E(φ, w)</translation>
    </message>
</context>
<context>
    <name>GashOverlay</name>
    <message>
        <source>Gash curves need the design run behind the result: run the design again (a reopened project keeps only the merged object).</source>
        <translation>切口曲线需要产生该结果的设计运行：请重新运行设计（重新打开的项目只保留合并后的物体）。</translation>
    </message>
    <message>
        <source>Gash curves could not be computed: %1</source>
        <translation>无法计算切口曲线：%1</translation>
    </message>
    <message numerus="yes">
        <source>Gash curves: %n segment(s), total length %1 (%2 s)</source>
        <translation>
            <numerusform>切口曲线：%n 段，总长度 %1（%2 秒）</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LabelsDock</name>
    <message>
        <source>Labels</source>
        <translation>标注</translation>
    </message>
    <message>
        <source>Base</source>
        <translation>基座</translation>
    </message>
    <message>
        <source>Animal</source>
        <translation>动物</translation>
    </message>
    <message>
        <source>Edit:</source>
        <translation>编辑：</translation>
    </message>
    <message>
        <source>Which axis of the mesh points up (views, grounding and salience cameras use it)</source>
        <translation>网格朝上的坐标轴（视图、接地和显著性相机都会用到）</translation>
    </message>
    <message>
        <source>Up axis:</source>
        <translation>向上轴：</translation>
    </message>
    <message>
        <source>Paint faces</source>
        <translation>绘制面</translation>
    </message>
    <message>
        <source>Drag over the shape in the view to move the faces under the brush into the chosen segment (right button still orbits)</source>
        <translation>在视图中拖过形状，将画笔下的面移入所选分段（右键仍用于旋转视图）</translation>
    </message>
    <message>
        <source>into segment </source>
        <translation>到分段 </translation>
    </message>
    <message>
        <source>Segment to paint into; a new number creates a new segment</source>
        <translation>要绘制到的分段；输入新编号将创建新分段</translation>
    </message>
    <message>
        <source>Brush radius, in percent of the shape&apos;s size</source>
        <translation>画笔半径，占形状尺寸的百分比</translation>
    </message>
    <message>
        <source>Click a face in the view to select its segment. Double-click a cell to edit it.</source>
        <translation>在视图中点击一个面以选择其分段。双击单元格进行编辑。</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1: (none)</source>
        <translation>%1：（无）</translation>
    </message>
    <message>
        <source>Choose a base and an animal in the Library.</source>
        <translation>请在形状库中选择一个基座和一个动物。</translation>
    </message>
    <message>
        <source>%1 — %2 faces, %3 segments, role %4</source>
        <translation>%1 — %2 个面，%3 个分段，角色：%4</translation>
    </message>
    <message>
        <source>animal</source>
        <translation>动物</translation>
    </message>
    <message>
        <source>base</source>
        <translation>基座</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>分段</translation>
    </message>
    <message>
        <source>Salient</source>
        <translation>显著</translation>
    </message>
    <message>
        <source>Not salient</source>
        <translation>不显著</translation>
    </message>
    <message>
        <source>What the brush paints: faces into a segment, or visual salience (Section 6.3) — salient faces should stay visible in the design</source>
        <translation>画笔绘制的内容：将面绘制到某个分段，或视觉显著性（第 6.3 节）— 显著的面应在设计中保持可见</translation>
    </message>
    <message>
        <source>size:</source>
        <translation>大小：</translation>
    </message>
    <message>
        <source>Painted salience: %1 faces salient, %2 not salient</source>
        <translation>已绘制的显著性：%1 个面显著，%2 个面不显著</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>画笔</translation>
    </message>
    <message>
        <source>Fill</source>
        <translation>填充</translation>
    </message>
    <message>
        <source>Brush: the faces within the brush size. Fill: one click paints the connected region of the clicked face&apos;s segment</source>
        <translation>画笔：画笔大小范围内的面。填充：单击即绘制所点击面所在分段的连通区域</translation>
    </message>
    <message>
        <source>Suggestion</source>
        <translation>建议</translation>
    </message>
    <message>
        <source>Show the suggested annotation of the shape (automatic upright, segments, names, labels, salience) to accept or discard; again: back to the segments</source>
        <translation>显示形状的建议标注（自动直立方向、分段、名称、标签、显著性）以接受或放弃；再次点击：返回分段</translation>
    </message>
    <message>
        <source>Suggestion •</source>
        <translation>建议 •</translation>
    </message>
</context>
<context>
    <name>LibraryDock</name>
    <message>
        <source>Library</source>
        <translation>形状库</translation>
    </message>
    <message>
        <source>Search by name, category or tag…</source>
        <translation>按名称、类别或标签搜索…</translation>
    </message>
    <message>
        <source>All roles</source>
        <translation>所有角色</translation>
    </message>
    <message>
        <source>Bases</source>
        <translation>基座</translation>
    </message>
    <message>
        <source>Animals</source>
        <translation>动物</translation>
    </message>
    <message>
        <source>All categories</source>
        <translation>所有类别</translation>
    </message>
    <message>
        <source>Use in design</source>
        <translation>用于设计</translation>
    </message>
    <message>
        <source>Make the selected shape the base or the animal (by its role). Double-click does the same.</source>
        <translation>将所选形状（按其角色）设为基座或动物。双击效果相同。</translation>
    </message>
    <message>
        <source>Import mesh…</source>
        <translation>导入网格…</translation>
    </message>
    <message>
        <source>Read a mesh file (OFF, OBJ, PLY, STL, glTF) with its sidecars into the library</source>
        <translation>将网格文件（OFF、OBJ、PLY、STL、glTF）及其附属文件读入形状库</translation>
    </message>
    <message>
        <source>Generating the default library… %1 shapes so far</source>
        <translation>正在生成默认形状库…已生成 %1 个形状</translation>
    </message>
    <message numerus="yes">
        <source>%n shape(s)</source>
        <translation>
            <numerusform>%n 个形状</numerusform>
        </translation>
    </message>
    <message>
        <source>Sort by name</source>
        <translation>按名称排序</translation>
    </message>
    <message>
        <source>Most similar to the base</source>
        <translation>与基础形状最相似</translation>
    </message>
    <message>
        <source>Most similar to the animal</source>
        <translation>与动物最相似</translation>
    </message>
    <message>
        <source>Order the shapes by name, or by the graph-kernel similarity of their part structure to the shape chosen as base or animal (Section 5.1: similar pairs make good designs)</source>
        <translation>按名称排序形状，或按其部件结构与所选基础形状或动物的图核相似度排序（第 5.1 节：相似的组合能产生好的设计）</translation>
    </message>
    <message>
        <source>Sorted by graph-kernel score against %1.</source>
        <translation>已按与 %1 的图核得分排序。</translation>
    </message>
    <message>
        <source>Choose a base to sort by similarity to it.</source>
        <translation>选择一个基础形状以按与其相似度排序。</translation>
    </message>
    <message>
        <source>Choose an animal to sort by similarity to it.</source>
        <translation>选择一个动物以按与其相似度排序。</translation>
    </message>
    <message numerus="yes">
        <source>Computing shape graphs… (%n left)</source>
        <translation>
            <numerusform>正在计算形状图…（剩余 %n 个）</numerusform>
        </translation>
    </message>
    <message>
        <source>The chosen shape has no graph in the library: sorted by name.</source>
        <translation>所选形状在库中没有图：已按名称排序。</translation>
    </message>
</context>
<context>
    <name>LibraryModel</name>
    <message>
        <source>animal</source>
        <translation>动物</translation>
    </message>
    <message>
        <source>base</source>
        <translation>基座</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 · %3&lt;br&gt;%4 faces, %5 segments&lt;br&gt;%6%7</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 · %3&lt;br&gt;%4 个面，%5 个分段&lt;br&gt;%6%7</translation>
    </message>
    <message>
        <source>no category</source>
        <translation>无类别</translation>
    </message>
    <message>
        <source>&lt;br&gt;tags: %1</source>
        <translation>&lt;br&gt;标签：%1</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>参考</translation>
    </message>
    <message>
        <source>no score</source>
        <translation>无得分</translation>
    </message>
    <message>
        <source>score %1</source>
        <translation>得分 %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;graph-kernel score against %1: %2</source>
        <translation>&lt;br&gt;与 %1 的图核得分：%2</translation>
    </message>
    <message>
        <source>not available</source>
        <translation>不可用</translation>
    </message>
</context>
<context>
    <name>LibraryRanking</name>
    <message>
        <source>No shape graph for %1 (it is left out of similarity sorting): %2</source>
        <translation>%1 没有形状图（不参与相似度排序）：%2</translation>
    </message>
</context>
<context>
    <name>LogDock</name>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Zoomorph projects (*.%1)</source>
        <translation>Zoomorph 项目 (*.%1)</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <source>3D view unavailable: %1</source>
        <translation>三维视图不可用：%1</translation>
    </message>
    <message numerus="yes">
        <source>Refinement of %1 + %2: best energy per generation (%n generation(s))</source>
        <translation>
            <numerusform>%1 + %2 的优化：每代的最佳能量（%n 代）</numerusform>
        </translation>
    </message>
    <message>
        <source>Designing…</source>
        <translation>正在设计…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <source>Zoomorph Studio %1 (Qt %2, VTK %3)</source>
        <translation>Zoomorph Studio %1（Qt %2，VTK %3）</translation>
    </message>
    <message>
        <source>3D view: %1</source>
        <translation>三维视图：%1</translation>
    </message>
    <message numerus="yes">
        <source>Plugins: %n found</source>
        <translation>
            <numerusform>插件：找到 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <source>Plugin: %1</source>
        <translation>插件：%1</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>撤销历史</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;已打开&gt;</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>新建项目(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open a project or a mesh</source>
        <translation>打开项目或网格</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Import Mesh…</source>
        <translation>导入网格(&amp;I)…</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>&amp;Export Design Result…</source>
        <translation>导出设计结果(&amp;E)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <source>Write the merged object to a mesh file (PLY, OBJ, STL or OFF) for printing</source>
        <translation>将融合后的物体写入网格文件（PLY、OBJ、STL 或 OFF）以供打印</translation>
    </message>
    <message>
        <source>Save Scree&amp;nshot…</source>
        <translation>保存截图(&amp;N)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>Ctrl+Z</source>
        <translation>Ctrl+Z</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Front View</source>
        <translation>前视图(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Side View</source>
        <translation>侧视图(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Top View</source>
        <translation>顶视图(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Three-Quarter View</source>
        <translation>四分之三视图(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Reset Camera</source>
        <translation>重置相机(&amp;R)</translation>
    </message>
    <message>
        <source>Alt+0</source>
        <translation>Alt+0</translation>
    </message>
    <message>
        <source>Colour by &amp;Segment</source>
        <translation>按分段着色(&amp;S)</translation>
    </message>
    <message>
        <source>Colour by &amp;VDR Label</source>
        <translation>按 VDR 标签着色(&amp;V)</translation>
    </message>
    <message>
        <source>Colour by Sa&amp;lience</source>
        <translation>按显著性着色(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Plain Colour</source>
        <translation>单色(&amp;P)</translation>
    </message>
    <message>
        <source>Show S&amp;keleton</source>
        <translation>显示骨架(&amp;K)</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Show &amp;Evaluated Placement</source>
        <translation>显示已评估的摆放(&amp;E)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <source>After &quot;Evaluate energy&quot;: the animal where the design places it on the base, with the parts that intrude into restricted zones in magenta</source>
        <translation>在“评估能量”之后：显示设计将动物放在基座上的位置，侵入受限区域的部分以洋红色显示</translation>
    </message>
    <message>
        <source>&amp;Docks</source>
        <translation>停靠窗口(&amp;D)</translation>
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation>重置布局(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>设计(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Evaluate Energy</source>
        <translation>评估能量(&amp;E)</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <source>&amp;Run Design</source>
        <translation>运行设计(&amp;R)</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>Search a placement, refine it with CMA-ES and merge the animal into the base</source>
        <translation>搜索摆放位置，用 CMA-ES 优化，并将动物融合进基座</translation>
    </message>
    <message>
        <source>Show Design &amp;Result</source>
        <translation>显示设计结果(&amp;R)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <source>Show the merged object instead of the base and the animal</source>
        <translation>显示融合后的物体，而不是基座和动物</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Plugins…</source>
        <translation>插件(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;About Zoomorph Studio</source>
        <translation>关于 Zoomorph Studio(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 &amp;Qt</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <source>%1[*] — Zoomorph Studio</source>
        <translation>%1[*] — Zoomorph Studio</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Base: %1 · Animal: %2</source>
        <translation>基座：%1 · 动物：%2</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>清空菜单</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>The project &quot;%1&quot; has unsaved changes. Save them?</source>
        <translation>项目“%1”有未保存的更改。是否保存？</translation>
    </message>
    <message>
        <source>New project.</source>
        <translation>新项目。</translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation>已打开项目 %1。</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <source>The project could not be opened; nothing was changed.
%1</source>
        <translation>无法打开项目；未作任何更改。
%1</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <source>The project could not be saved.
%1</source>
        <translation>无法保存项目。
%1</translation>
    </message>
    <message>
        <source>Saved project %1.</source>
        <translation>已保存项目 %1。</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>Export design result</source>
        <translation>导出设计结果</translation>
    </message>
    <message>
        <source>There is no design result yet: run the design first (Ctrl+R).</source>
        <translation>尚无设计结果：请先运行设计（Ctrl+R）。</translation>
    </message>
    <message>
        <source>Export the design result</source>
        <translation>导出设计结果</translation>
    </message>
    <message>
        <source>%1-%2.ply</source>
        <translation>%1-%2.ply</translation>
    </message>
    <message>
        <source>Meshes (*.ply *.obj *.stl *.off)</source>
        <translation>网格 (*.ply *.obj *.stl *.off)</translation>
    </message>
    <message>
        <source>%1: cannot write this format (use .ply, .obj, .stl or .off)</source>
        <translation>%1：无法写入此格式（请使用 .ply、.obj、.stl 或 .off）</translation>
    </message>
    <message>
        <source>The result could not be written.
%1</source>
        <translation>无法写入结果。
%1</translation>
    </message>
    <message>
        <source>Exported the design result (%1 faces) to %2.</source>
        <translation>已将设计结果（%1 个面）导出到 %2。</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <source>Import a mesh</source>
        <translation>导入网格</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>正在导入 %1…</translation>
    </message>
    <message>
        <source>Import mesh</source>
        <translation>导入网格</translation>
    </message>
    <message>
        <source>The mesh could not be imported; nothing was changed.
%1</source>
        <translation>无法导入网格；未作任何更改。
%1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Imported %1 (%2 faces) as the %3.</source>
        <translation>已将 %1（%2 个面）导入为%3。</translation>
    </message>
    <message>
        <source>animal</source>
        <translation>动物</translation>
    </message>
    <message>
        <source>base</source>
        <translation>基座</translation>
    </message>
    <message>
        <source>Using %1 as the %2.</source>
        <translation>将 %1 用作%2。</translation>
    </message>
    <message>
        <source>Open shape</source>
        <translation>打开形状</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is neither a default-library shape (%2) nor a file.</source>
        <translation>“%1”既不是默认形状库中的形状（%2），也不是文件。</translation>
    </message>
    <message>
        <source>An autosaved project could not be read and was removed: %1</source>
        <translation>无法读取自动保存的项目，已将其删除：%1</translation>
    </message>
    <message>
        <source>an untitled project</source>
        <translation>未命名项目</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message>
        <source>Zoomorph Studio did not exit normally. Recover the autosaved state of %1 from %2?</source>
        <translation>Zoomorph Studio 未正常退出。是否恢复 %1 于 %2 自动保存的状态？</translation>
    </message>
    <message>
        <source>Autosaved work discarded.</source>
        <translation>已丢弃自动保存的工作。</translation>
    </message>
    <message>
        <source>Recovered autosaved work (%1).</source>
        <translation>已恢复自动保存的工作（%1）。</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>保存截图</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>%1: could not be written</source>
        <translation>%1：无法写入</translation>
    </message>
    <message>
        <source>Screenshot saved to %1.</source>
        <translation>截图已保存到 %1。</translation>
    </message>
    <message>
        <source>About Zoomorph Studio</source>
        <translation>关于 Zoomorph Studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Zoomorph Studio %1&lt;/h3&gt;&lt;p&gt;Computational zoomorphic design: merging a man-made base shape with an animal into one object that keeps the base&apos;s function, after Duncan et al., &quot;Zoomorphic Design&quot; (SIGGRAPH 2015).&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3&lt;br&gt;3D view: %4&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Zoomorph Studio %1&lt;/h3&gt;&lt;p&gt;计算式拟动物造型设计：将人造基座形状与动物融合为一个保留基座功能的物体，基于 Duncan 等人的“Zoomorphic Design”（SIGGRAPH 2015）。&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3&lt;br&gt;三维视图：%4&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Plugins</source>
        <translation>插件</translation>
    </message>
    <message>
        <source>No plugins were found.</source>
        <translation>未找到插件。</translation>
    </message>
    <message>
        <source>Re&amp;fine from Selected Node</source>
        <translation>从所选节点细化(&amp;F)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <source>Refine the correspondence the current weights select in the cached search, and merge it</source>
        <translation>细化当前权重在缓存搜索中所选的对应关系，并进行合并</translation>
    </message>
    <message>
        <source>&amp;Merge Controlled Base Shape</source>
        <translation>合并受控的基础形状(&amp;M)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+M</source>
        <translation>Ctrl+Shift+M</translation>
    </message>
    <message>
        <source>Merge the animal into the base shape set with the base-stiffness slider</source>
        <translation>将动物与通过基础刚度滑块设置的基础形状合并</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>首选项(&amp;P)…</translation>
    </message>
    <message>
        <source>Ctrl+,</source>
        <translation>Ctrl+,</translation>
    </message>
    <message>
        <source>Show &amp;Gash Curves</source>
        <translation>显示切口曲线(&amp;G)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+G</source>
        <translation>Ctrl+Shift+G</translation>
    </message>
    <message>
        <source>Over the design result: the curves where the base surface cuts the animal, in red</source>
        <translation>在设计结果上以红色显示基础形状表面切过动物的曲线</translation>
    </message>
    <message>
        <source>Open a batch folder (zoomorph batch -o FOLDER)</source>
        <translation>打开批处理文件夹（zoomorph batch -o 文件夹）</translation>
    </message>
    <message>
        <source>Open batch</source>
        <translation>打开批处理</translation>
    </message>
    <message>
        <source>Opened the batch %1 (%2 pairs).</source>
        <translation>已打开批处理 %1（%2 对）。</translation>
    </message>
    <message>
        <source>Open batch pair</source>
        <translation>打开批处理配对</translation>
    </message>
    <message>
        <source>Opened %1 + %2 with its batch result %3.</source>
        <translation>已打开 %1 + %2 及其批处理结果 %3。</translation>
    </message>
    <message>
        <source>Automatic annotation</source>
        <translation>自动标注</translation>
    </message>
    <message>
        <source>%1
The shape stays as it was: segment and label it by hand, or choose other settings and press Suggest.</source>
        <translation>%1
形状保持不变：请手动分段和标注，或选择其他设置后点击“建议”。</translation>
    </message>
    <message>
        <source>Suggested an annotation of %1: accept or discard it in the Labels dock.</source>
        <translation>已为 %1 建议标注：请在标签面板中接受或放弃。</translation>
    </message>
    <message>
        <source>Open &amp;Batch…</source>
        <translation>打开批处理(&amp;B)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+B</source>
        <translation>Ctrl+Shift+B</translation>
    </message>
    <message>
        <source>Annotating %1 automatically (upright, segments, names, labels, salience)…</source>
        <translation>正在自动标注 %1（直立方向、分段、名称、标签、显著性）…</translation>
    </message>
</context>
<context>
    <name>MonitorDock</name>
    <message>
        <source>Optimisation Monitor</source>
        <translation>优化监视器</translation>
    </message>
    <message>
        <source>Run a design to see the energy per refinement generation.</source>
        <translation>运行设计以查看每一代优化的能量。</translation>
    </message>
</context>
<context>
    <name>PaintFacesCommand</name>
    <message>
        <source>Paint 1 face of %1 into segment %2</source>
        <translation>将 %1 的 1 个面绘制到分段 %2</translation>
    </message>
    <message>
        <source>Paint %1 faces of %2 into segment %3</source>
        <translation>将 %2 的 %1 个面绘制到分段 %3</translation>
    </message>
</context>
<context>
    <name>PaintSalienceCommand</name>
    <message>
        <source>Paint 1 face of %1 salient</source>
        <translation>将 %1 的 1 个面绘制为显著</translation>
    </message>
    <message>
        <source>Paint %1 faces of %2 salient</source>
        <translation>将 %2 的 %1 个面绘制为显著</translation>
    </message>
    <message>
        <source>Paint 1 face of %1 not salient</source>
        <translation>将 %1 的 1 个面绘制为不显著</translation>
    </message>
    <message>
        <source>Paint %1 faces of %2 not salient</source>
        <translation>将 %2 的 %1 个面绘制为不显著</translation>
    </message>
</context>
<context>
    <name>PosePanel</name>
    <message>
        <source>Pose: pinned handles (Sec. 9)</source>
        <translation>姿态：固定的控制点（第 9 节）</translation>
    </message>
    <message>
        <source>Handles held where you dropped them (base frame coordinates)</source>
        <translation>保持在放置位置的控制点（基础坐标系）</translation>
    </message>
    <message>
        <source>Unpin</source>
        <translation>取消固定</translation>
    </message>
    <message>
        <source>Release the selected handle: the refinement may move it again</source>
        <translation>释放所选控制点：优化可以再次移动它</translation>
    </message>
    <message>
        <source>Clear all</source>
        <translation>全部清除</translation>
    </message>
    <message>
        <source>Release every pinned handle</source>
        <translation>释放所有固定的控制点</translation>
    </message>
    <message>
        <source>Unpin handle %1</source>
        <translation>取消固定控制点 %1</translation>
    </message>
    <message>
        <source>Clear the pinned handles</source>
        <translation>清除固定的控制点</translation>
    </message>
    <message>
        <source>Handle %1 at (%2, %3, %4)</source>
        <translation>控制点 %1 位于 (%2, %3, %4)</translation>
    </message>
    <message>
        <source>After a design: turn on Pose handles (Ctrl+Shift+H) and drag a handle in the view to pin it.</source>
        <translation>设计完成后：打开姿态控制点（Ctrl+Shift+H），在视图中拖动控制点即可将其固定。</translation>
    </message>
    <message>
        <source>Drag a handle in the view to pin it there (Ctrl+Shift+H shows the handles).</source>
        <translation>在视图中拖动控制点即可将其固定在该处（Ctrl+Shift+H 显示控制点）。</translation>
    </message>
    <message numerus="yes">
        <source>%n handle(s) pinned: Refine from this pose holds them there.</source>
        <translation>
            <numerusform>已固定 %n 个控制点：“从此姿态优化”会将其保持在原处。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source>Language of menus, docks and messages</source>
        <translation>菜单、停靠窗口和消息的语言</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <source>The new language applies when Zoomorph Studio is started again.</source>
        <translation>新语言将在下次启动 Zoomorph Studio 时生效。</translation>
    </message>
</context>
<context>
    <name>ProjectDocument</name>
    <message>
        <source>segment %1</source>
        <translation>分段 %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>Choose %1 as the base</source>
        <translation>选择 %1 作为基座</translation>
    </message>
    <message>
        <source>Choose %1 as the animal</source>
        <translation>选择 %1 作为动物</translation>
    </message>
    <message>
        <source>Rename %1 of %2 to &quot;%3&quot;</source>
        <translation>将 %2 的 %1 重命名为“%3”</translation>
    </message>
    <message>
        <source>restricted</source>
        <translation>受限</translation>
    </message>
    <message>
        <source>free</source>
        <translation>自由</translation>
    </message>
    <message>
        <source>Set %1 of %2 to %3, distance %4</source>
        <translation>将 %2 的 %1 设为%3，距离 %4</translation>
    </message>
    <message>
        <source>Mark %1 of %2 salient</source>
        <translation>将 %2 的 %1 标记为显著</translation>
    </message>
    <message>
        <source>Mark %1 of %2 not salient</source>
        <translation>将 %2 的 %1 标记为不显著</translation>
    </message>
    <message>
        <source>Accept the suggested annotation of %1</source>
        <translation>接受 %1 的建议标注</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Zoomorph Studio</source>
        <translation>Zoomorph Studio</translation>
    </message>
</context>
<context>
    <name>RemoveShapeCommand</name>
    <message>
        <source>Close %1</source>
        <translation>关闭 %1</translation>
    </message>
</context>
<context>
    <name>SceneController</name>
    <message>
        <source>Paint faces of %1 into segment %2</source>
        <translation>将 %1 的面绘制到分段 %2</translation>
    </message>
    <message>
        <source>Pin handle %1 of %2</source>
        <translation>固定 %2 的控制点 %1</translation>
    </message>
    <message>
        <source>Paint salience onto %1</source>
        <translation>在 %1 上绘制显著性</translation>
    </message>
    <message>
        <source>Erase salience from %1</source>
        <translation>清除 %1 上的显著性</translation>
    </message>
</context>
<context>
    <name>SegmentDelegate</name>
    <message>
        <source>free</source>
        <translation>自由</translation>
    </message>
    <message>
        <source>restricted</source>
        <translation>受限</translation>
    </message>
    <message>
        <source>number or inf</source>
        <translation>数字或 inf</translation>
    </message>
</context>
<context>
    <name>SegmentTableModel</name>
    <message>
        <source>restricted</source>
        <translation>受限</translation>
    </message>
    <message>
        <source>free</source>
        <translation>自由</translation>
    </message>
    <message>
        <source>Zone α (Section 6.1): restricted zones keep the animal out near this part, free zones let it in.</source>
        <translation>区域 α（第 6.1 节）：受限区域让动物远离此部件，自由区域允许动物进入。</translation>
    </message>
    <message>
        <source>Distance β of the zone, in model units; type &quot;inf&quot; for ∞.</source>
        <translation>区域的距离 β，以模型单位计；输入“inf”表示 ∞。</translation>
    </message>
    <message>
        <source>Visually salient (Section 6.3): should stay visible in the design.</source>
        <translation>视觉显著（第 6.3 节）：在设计中应保持可见。</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>分段</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Zone α</source>
        <translation>区域 α</translation>
    </message>
    <message>
        <source>Distance β</source>
        <translation>距离 β</translation>
    </message>
    <message>
        <source>Salient</source>
        <translation>显著</translation>
    </message>
    <message>
        <source>Faces</source>
        <translation>面数</translation>
    </message>
</context>
<context>
    <name>SelectShapeCommand</name>
    <message>
        <source>Clear the base</source>
        <translation>清除基座</translation>
    </message>
    <message>
        <source>Clear the animal</source>
        <translation>清除动物</translation>
    </message>
    <message>
        <source>Use %1 as the base</source>
        <translation>将 %1 用作基座</translation>
    </message>
    <message>
        <source>Use %1 as the animal</source>
        <translation>将 %1 用作动物</translation>
    </message>
</context>
<context>
    <name>SetResultCommand</name>
    <message>
        <source>Design %1 + %2</source>
        <translation>设计 %1 + %2</translation>
    </message>
    <message>
        <source>Remove the design result</source>
        <translation>移除设计结果</translation>
    </message>
    <message>
        <source>Refine %1 + %2 from a search node</source>
        <translation>从搜索节点细化 %1 + %2</translation>
    </message>
    <message>
        <source>Merge the controlled base shape of %1 + %2</source>
        <translation>合并 %1 + %2 的受控基础形状</translation>
    </message>
    <message>
        <source>Refine %1 + %2 from the pose</source>
        <translation>从姿态优化 %1 + %2</translation>
    </message>
</context>
<context>
    <name>SetUpAxisCommand</name>
    <message>
        <source>Set up axis of %1 to %2</source>
        <translation>将 %1 的向上轴设为 %2</translation>
    </message>
</context>
<context>
    <name>SetWeightCommand</name>
    <message>
        <source>Set weight of %1 to %2</source>
        <translation>将 %1 的权重设为 %2</translation>
    </message>
</context>
<context>
    <name>ShapeCatalog</name>
    <message>
        <source>Default library shape %1 could not be generated: %2</source>
        <translation>无法生成默认形状库中的形状 %1：%2</translation>
    </message>
</context>
<context>
    <name>ShapeScene::Impl</name>
    <message>
        <source>Colours: segments</source>
        <translation>颜色：分段</translation>
    </message>
    <message>
        <source>Colours: VDR labels (red = restricted, green = free; lighter = finite distance)</source>
        <translation>颜色：VDR 标签（红 = 受限，绿 = 自由；较浅 = 有限距离）</translation>
    </message>
    <message>
        <source>Colours: salience (orange = salient)</source>
        <translation>颜色：显著性（橙色 = 显著）</translation>
    </message>
    <message>
        <source>Colours: plain</source>
        <translation>颜色：单色</translation>
    </message>
    <message>
        <source>Design result: the merged object (Ctrl+Shift+R shows the base and the animal)</source>
        <translation>设计结果：融合后的物体（Ctrl+Shift+R 显示基座和动物）</translation>
    </message>
    <message>
        <source>Evaluated placement: the animal on the base; magenta = inside a restricted zone</source>
        <translation>已评估的摆放：动物位于基座上；洋红色 = 位于受限区域内</translation>
    </message>
    <message>
        <source>Red: gash curves, where the base surface cuts the animal</source>
        <translation>红色：切口曲线，即基础形状表面切过动物之处</translation>
    </message>
</context>
<context>
    <name>SuggestionPanel</name>
    <message>
        <source>as base</source>
        <translation>作为基座</translation>
    </message>
    <message>
        <source>as animal</source>
        <translation>作为动物</translation>
    </message>
    <message>
        <source>Annotate the shape as a base (VDR labels from labelled bases) or as an animal (skeleton, skinning weights, salient head)</source>
        <translation>将形状标注为基座（来自已标注基座的 VDR 标签）或动物（骨架、蒙皮权重、显著的头部）</translation>
    </message>
    <message>
        <source>Category (chair, table, ...): the VDR labels come from the labelled bases of this category; empty: from every labelled base</source>
        <translation>类别（chair、table 等）：VDR 标签来自该类别的已标注基座；留空：来自所有已标注基座</translation>
    </message>
    <message>
        <source>Suggest</source>
        <translation>建议</translation>
    </message>
    <message>
        <source>Run the automatic annotation (upright, segmentation, names, labels, salience, skeleton)</source>
        <translation>运行自动标注（直立方向、分段、名称、标签、显著性、骨架）</translation>
    </message>
    <message>
        <source>Keep the segmentation</source>
        <translation>保留分段</translation>
    </message>
    <message>
        <source>Name and label the current segments instead of segmenting the shape anew</source>
        <translation>为现有分段命名和标注，而不重新分段</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>编号</translation>
    </message>
    <message>
        <source>Suggested name</source>
        <translation>建议名称</translation>
    </message>
    <message>
        <source>VDR label</source>
        <translation>VDR 标签</translation>
    </message>
    <message>
        <source>Salient</source>
        <translation>显著</translation>
    </message>
    <message>
        <source>Saliency</source>
        <translation>显著度</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>面积</translation>
    </message>
    <message>
        <source>Mean mesh saliency of the segment (Lee et al. 2005), 0 to 1: how much its curvature stands out from its surroundings</source>
        <translation>该分段的平均网格显著度（Lee 等，2005），0 到 1：其曲率相对周围的突出程度</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>接受</translation>
    </message>
    <message>
        <source>Replace the shape&apos;s segments and labels with the suggestion (one undo step); edit them in the segment table afterwards</source>
        <translation>用建议替换形状的分段和标签（一步撤销）；之后可在分段表中编辑</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>放弃</translation>
    </message>
    <message>
        <source>Starting the automatic annotation…</source>
        <translation>正在启动自动标注…</translation>
    </message>
    <message>
        <source>Annotating %1…</source>
        <translation>正在标注 %1…</translation>
    </message>
    <message>
        <source>No suggestion for %1: &quot;Suggest&quot; runs the automatic annotation.</source>
        <translation>%1 没有建议：“建议”将运行自动标注。</translation>
    </message>
    <message>
        <source>Up %1 (estimated, confidence %2)</source>
        <translation>向上 %1（估计，置信度 %2）</translation>
    </message>
    <message>
        <source>Up %1 (given)</source>
        <translation>向上 %1（给定）</translation>
    </message>
    <message>
        <source>%1 segments as the %2, named from the %3</source>
        <translation>%1 个分段，作为%2，按%3命名</translation>
    </message>
    <message>
        <source>animal</source>
        <translation>动物</translation>
    </message>
    <message>
        <source>base</source>
        <translation>基座</translation>
    </message>
    <message>
        <source>skeleton</source>
        <translation>骨架</translation>
    </message>
    <message>
        <source>position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>VDR labels from %1 labelled base(s), %2 face overrides</source>
        <translation>VDR 标签来自 %1 个已标注基座，%2 个面覆盖</translation>
    </message>
    <message>
        <source>Salient: %1 (highest mesh saliency; no head found)</source>
        <translation>显著：%1（网格显著度最高；未找到头部）</translation>
    </message>
    <message>
        <source>Salient: %1</source>
        <translation>显著：%1</translation>
    </message>
    <message>
        <source>Skeleton of %1 joints with bone-heat weights</source>
        <translation>含 %1 个关节的骨架及骨热权重</translation>
    </message>
    <message>
        <source>Deformer: free-form lattice (no skeleton)</source>
        <translation>变形器：自由变形晶格（无骨架）</translation>
    </message>
    <message>
        <source>restricted</source>
        <translation>受限</translation>
    </message>
    <message>
        <source>free</source>
        <translation>自由</translation>
    </message>
    <message>
        <source>salient</source>
        <translation>显著</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
</context>
<context>
    <name>TermParameterPanel</name>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
</context>
<context>
    <name>VdrLabel</name>
    <message>
        <source>expected &quot;free&quot; or &quot;restricted&quot;</source>
        <translation>应为“free”或“restricted”</translation>
    </message>
</context>
<context>
    <name>Viewport</name>
    <message>
        <source>&lt;h3&gt;3D view unavailable&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;Everything else works: the library, labels, design and project files do not need OpenGL.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;三维视图不可用&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;其他功能均可使用：形状库、标注、设计和项目文件都不需要 OpenGL。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>none (%1)</source>
        <translation>无（%1）</translation>
    </message>
    <message>
        <source>OpenGL %1 — %2</source>
        <translation>OpenGL %1 — %2</translation>
    </message>
</context>
<context>
    <name>VtkOpenGLWidget</name>
    <message>
        <source>The viewport got no valid OpenGL context.</source>
        <translation>视口未获得有效的 OpenGL 上下文。</translation>
    </message>
    <message>
        <source>The viewport got OpenGL %1.%2; VTK needs 3.2 or newer.</source>
        <translation>视口获得的是 OpenGL %1.%2；VTK 需要 3.2 或更高版本。</translation>
    </message>
    <message>
        <source>VTK could not initialise from the OpenGL context (OpenGL %1.%2).</source>
        <translation>VTK 无法从 OpenGL 上下文初始化（OpenGL %1.%2）。</translation>
    </message>
</context>
<context>
    <name>zm::doc</name>
    <message>
        <source>Preparing the design problem (placement, proxies, deformation model)…</source>
        <translation>正在准备设计问题（摆放、代理网格、变形模型）…</translation>
    </message>
    <message>
        <source>Searching correspondences and placements…</source>
        <translation>正在搜索对应关系和摆放位置…</translation>
    </message>
    <message>
        <source>Refining: generation %1 of at most %2, E = %3</source>
        <translation type="vanished">优化中：第 %1 代（最多 %2 代），E = %3</translation>
    </message>
    <message>
        <source>Searching: %1 of %2 candidates</source>
        <translation type="vanished">搜索中：%2 个候选中的第 %1 个</translation>
    </message>
    <message>
        <source>Deforming the full-resolution shapes…</source>
        <translation>正在变形全分辨率形状…</translation>
    </message>
    <message>
        <source>Merging (removals, volumetric union, seam smoothing)…</source>
        <translation>正在融合（移除、体素并集、接缝平滑）…</translation>
    </message>
    <message>
        <source>Merging: %1</source>
        <translation>融合中：%1</translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Animal deformation</source>
        <translation type="vanished">动物变形</translation>
    </message>
    <message>
        <source>How far the animal is bent away from its rest shape (E_df^a, Eq. 3)</source>
        <translation type="vanished">动物偏离其静止形状的程度（E_df^a，式 3）</translation>
    </message>
    <message>
        <source>Base deformation</source>
        <translation type="vanished">基座变形</translation>
    </message>
    <message>
        <source>How much the base is scaled away from its design (E_df^b, Eq. 4)</source>
        <translation type="vanished">基座相对其原始设计的缩放程度（E_df^b，式 4）</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation type="vanished">配准</translation>
    </message>
    <message>
        <source>How well the animal&apos;s surface follows the base&apos;s functional zones (E_reg, Eq. 5)</source>
        <translation type="vanished">动物表面贴合基座功能区域的程度（E_reg，式 5）</translation>
    </message>
    <message>
        <source>Visual salience</source>
        <translation type="vanished">视觉显著性</translation>
    </message>
    <message>
        <source>How much of the animal&apos;s salient parts stays visible (E_vs, Eq. 6)</source>
        <translation type="vanished">动物显著部位保持可见的程度（E_vs，式 6）</translation>
    </message>
    <message>
        <source>Gash</source>
        <translation type="vanished">切口</translation>
    </message>
    <message>
        <source>Penalty for cuts through the animal where base parts leave it (E_gash, Eq. 7)</source>
        <translation type="vanished">基座部件穿出动物处造成切口的惩罚（E_gash，式 7）</translation>
    </message>
    <message>
        <source>Binding the deformer and the energy terms…</source>
        <translation>正在绑定变形器和能量项…</translation>
    </message>
    <message>
        <source>Evaluating the energy terms…</source>
        <translation>正在评估能量项…</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>不能为空</translation>
    </message>
    <message>
        <source>expected &quot;library&quot; or &quot;file&quot;</source>
        <translation>应为“library”或“file”</translation>
    </message>
    <message>
        <source>cannot load %1: %2</source>
        <translation>无法加载 %1：%2</translation>
    </message>
    <message>
        <source>expected &quot;base&quot; or &quot;animal&quot;</source>
        <translation>应为“base”或“animal”</translation>
    </message>
    <message>
        <source>expected an axis such as &quot;+y&quot; or &quot;-z&quot;</source>
        <translation>应为坐标轴，例如“+y”或“-z”</translation>
    </message>
    <message>
        <source>has %1 entries but the mesh has %2 faces (did the mesh file change?)</source>
        <translation>有 %1 个条目，但网格有 %2 个面（网格文件是否已更改？）</translation>
    </message>
    <message>
        <source>expected a segment id &gt;= 0</source>
        <translation>应为 &gt;= 0 的分段编号</translation>
    </message>
    <message>
        <source>segment %1 appears twice</source>
        <translation>分段 %1 出现了两次</translation>
    </message>
    <message>
        <source>face %1 does not exist (the mesh has %2 faces)</source>
        <translation>面 %1 不存在（网格共有 %2 个面）</translation>
    </message>
    <message>
        <source>refers to shape &quot;%1&quot;, which the project does not have</source>
        <translation>引用了项目中不存在的形状“%1”</translation>
    </message>
    <message>
        <source>expected a non-negative integer in a string</source>
        <translation>应为字符串形式的非负整数</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>应为对象</translation>
    </message>
    <message>
        <source>must not be negative</source>
        <translation>不能为负</translation>
    </message>
    <message>
        <source>vertex %1 is not finite</source>
        <translation>顶点 %1 不是有限值</translation>
    </message>
    <message>
        <source>face %1 refers to vertex %2 (the mesh has %3)</source>
        <translation>面 %1 引用了顶点 %2（网格共有 %3 个顶点）</translation>
    </message>
    <message>
        <source>project</source>
        <translation>项目</translation>
    </message>
    <message>
        <source>not a Zoomorph project (invalid JSON at byte %1: %2)</source>
        <translation>不是 Zoomorph 项目（第 %1 字节处 JSON 无效：%2）</translation>
    </message>
    <message>
        <source>not a Zoomorph project (the JSON is not an object)</source>
        <translation>不是 Zoomorph 项目（JSON 不是对象）</translation>
    </message>
    <message>
        <source>not a Zoomorph project (expected &quot;%1&quot;)</source>
        <translation>不是 Zoomorph 项目（应为“%1”）</translation>
    </message>
    <message>
        <source>the project was written by a newer Zoomorph (project format version %1; this version reads up to %2). Update Zoomorph to open it.</source>
        <translation>该项目由更新版本的 Zoomorph 写入（项目格式版本 %1；本版本最高支持 %2）。请更新 Zoomorph 后再打开。</translation>
    </message>
    <message>
        <source>unknown project format version %1</source>
        <translation>未知的项目格式版本 %1</translation>
    </message>
    <message>
        <source>id &quot;%1&quot; appears twice</source>
        <translation>标识“%1”出现了两次</translation>
    </message>
    <message>
        <source>weights must not be negative</source>
        <translation>权重不能为负</translation>
    </message>
    <message>
        <source>no such file</source>
        <translation>文件不存在</translation>
    </message>
    <message>
        <source>%1 polygons were triangulated</source>
        <translation>已对 %1 个多边形进行三角化</translation>
    </message>
    <message>
        <source>no segmentation found: all faces are in one segment &quot;whole&quot; (paint faces to split it)</source>
        <translation>未找到分段：所有面都在同一个分段“whole”中（可通过绘制面来拆分）</translation>
    </message>
    <message>
        <source>%1: unknown error</source>
        <translation>%1：未知错误</translation>
    </message>
    <message>
        <source>Meshes (%1)</source>
        <translation>网格 (%1)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <source>base segment %1: removed by the user</source>
        <translation>基础分段 %1：已由用户移除</translation>
    </message>
    <message>
        <source>base segment %1: removed automatically (covered by animal segment %2, no gash, neighbours overlapped)</source>
        <translation>基础分段 %1：已自动移除（由动物分段 %2 覆盖，无切口，相邻分段已重叠）</translation>
    </message>
    <message>
        <source>no corresponding animal segment</source>
        <translation>没有对应的动物分段</translation>
    </message>
    <message>
        <source>removing it would reveal a gash (%1 voxels)</source>
        <translation>移除它会露出切口（%1 个体素）</translation>
    </message>
    <message>
        <source>adjacent segments not overlapped: %1</source>
        <translation>未重叠的相邻分段：%1</translation>
    </message>
    <message>
        <source>base segment %1: kept (%2)</source>
        <translation>基础分段 %1：保留（%2）</translation>
    </message>
    <message>
        <source>conditions not met</source>
        <translation>条件不满足</translation>
    </message>
    <message>
        <source>Evaluating the controlled configuration…</source>
        <translation>正在评估受控配置…</translation>
    </message>
    <message>
        <source>Refining from search node %1…</source>
        <translation>正在从搜索节点 %1 细化…</translation>
    </message>
    <message>
        <source>Attachment</source>
        <translation type="vanished">连接</translation>
    </message>
    <message>
        <source>Keeps the animal attached to the base so the merged object is one piece</source>
        <translation type="vanished">使动物与基础形状保持连接，让合并后的物体成为一个整体</translation>
    </message>
    <message>
        <source>Refining%4: generation %1 of at most %2, E = %3</source>
        <translation>正在优化%4：第 %1 代，最多 %2 代，E = %3</translation>
    </message>
    <message>
        <source>Searching%3: %1 of %2 candidates</source>
        <translation>正在搜索%3：%2 个候选中的第 %1 个</translation>
    </message>
    <message>
        <source>Designing animal %1 of %2 (%3) against the deformed base…</source>
        <translation>正在针对变形后的基础形状设计第 %1 个动物（共 %2 个，%3）…</translation>
    </message>
    <message>
        <source>expected three numbers</source>
        <translation>应为三个数字</translation>
    </message>
    <message>
        <source>expected finite numbers</source>
        <translation>应为有限数字</translation>
    </message>
    <message>
        <source>Finding the skeleton (mean curvature flow)…</source>
        <translation>正在求骨架（平均曲率流）…</translation>
    </message>
    <message>
        <source>Estimating the upright…</source>
        <translation>正在估计直立方向…</translation>
    </message>
    <message>
        <source>Segmenting (shape diameter function)…</source>
        <translation>正在分段（形状直径函数）…</translation>
    </message>
    <message>
        <source>Naming the segments, suggesting labels and salience…</source>
        <translation>正在命名分段、建议标签和显著性…</translation>
    </message>
    <message>
        <source>Computing the skinning weights (bone heat)…</source>
        <translation>正在计算蒙皮权重（骨热）…</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1: the automatic annotation failed (%2)</source>
        <translation>%1：自动标注失败（%2）</translation>
    </message>
    <message>
        <source>%1: the automatic annotation failed (unknown error)</source>
        <translation>%1：自动标注失败（未知错误）</translation>
    </message>
    <message>
        <source>a loose fragment of %1 faces: removed after the merge</source>
        <translation>一个包含 %1 个面的游离碎片：合并后已移除</translation>
    </message>
    <message>
        <source>role %1 and category &quot;%2&quot; from %3</source>
        <translation>角色 %1 和类别“%2”来自 %3</translation>
    </message>
    <message>
        <source>%1 was not used: %2</source>
        <translation>%1 未被使用：%2</translation>
    </message>
    <message>
        <source>expected three lattice sizes</source>
        <translation>应为三个晶格尺寸</translation>
    </message>
    <message>
        <source>expected a lattice size from 2 to 64</source>
        <translation>晶格尺寸应为 2 到 64</translation>
    </message>
    <message>
        <source>expected &quot;lbs&quot; or &quot;ffd&quot;</source>
        <translation>应为“lbs”或“ffd”</translation>
    </message>
    <message>
        <source>expected 2 to 100000 joints</source>
        <translation>关节数应为 2 到 100000</translation>
    </message>
    <message>
        <source>joint %1 is not finite</source>
        <translation>关节 %1 不是有限值</translation>
    </message>
    <message>
        <source>expected at least one bone</source>
        <translation>应至少有一根骨骼</translation>
    </message>
    <message>
        <source>expected [parent, child]</source>
        <translation>应为 [父, 子]</translation>
    </message>
    <message>
        <source>joins joints %1 and %2 (the skeleton has %3)</source>
        <translation>连接关节 %1 和 %2（骨架有 %3 个）</translation>
    </message>
    <message>
        <source>are %1 × %2 but the mesh has %3 vertices and the skeleton %4 bones (did the mesh file change?)</source>
        <translation>为 %1 × %2，但网格有 %3 个顶点、骨架有 %4 根骨骼（网格文件是否已更改？）</translation>
    </message>
    <message>
        <source>weight %1 is not finite</source>
        <translation>权重 %1 不是有限值</translation>
    </message>
</context>
<context>
    <name>zm::doc::DesignSession</name>
    <message>
        <source>rigid placement (no segment pairs)</source>
        <translation>刚性放置（无分段配对）</translation>
    </message>
</context>
<context>
    <name>zm::doc::Log</name>
    <message>
        <source>info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>error</source>
        <translation>错误</translation>
    </message>
</context>
<context>
    <name>zm::doc::Reader</name>
    <message>
        <source>expected an object</source>
        <translation>应为对象</translation>
    </message>
    <message>
        <source>expected an array</source>
        <translation>应为数组</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>应为字符串</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>应为 true 或 false</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>应为数字</translation>
    </message>
    <message>
        <source>expected an integer</source>
        <translation>应为整数</translation>
    </message>
    <message>
        <source>expected a non-negative number or &quot;inf&quot;</source>
        <translation>应为非负数或“inf”</translation>
    </message>
    <message>
        <source>is not valid base64</source>
        <translation>不是有效的 base64</translation>
    </message>
    <message>
        <source>holds %1 bytes, expected %2</source>
        <translation>包含 %1 字节，应为 %2</translation>
    </message>
</context>
<context>
    <name>zm::doc::ShapeSource</name>
    <message>
        <source>%1 (default library)</source>
        <translation>%1（默认形状库）</translation>
    </message>
</context>
<context>
    <name>zm::gui</name>
    <message>
        <source>Open a project (.zoomorph) or a mesh file.</source>
        <translation>打开项目（.zoomorph）或网格文件。</translation>
    </message>
    <message>
        <source>file</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Use this default-library shape or mesh file as the base.</source>
        <translation>将此默认形状库中的形状或网格文件用作基座。</translation>
    </message>
    <message>
        <source>name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Use this default-library shape or mesh file as the animal.</source>
        <translation>将此默认形状库中的形状或网格文件用作动物。</translation>
    </message>
    <message>
        <source>Save a picture of the window to this PNG and exit.</source>
        <translation>将窗口截图保存到此 PNG 文件后退出。</translation>
    </message>
    <message>
        <source>Window size, e.g. 1440x900.</source>
        <translation>窗口大小，例如 1440x900。</translation>
    </message>
    <message>
        <source>WxH</source>
        <translation>宽x高</translation>
    </message>
    <message>
        <source>Colour mode: segments, vdr, salience or plain.</source>
        <translation>着色模式：segments、vdr、salience 或 plain。</translation>
    </message>
    <message>
        <source>mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <source>Camera: front, side, top or iso.</source>
        <translation>相机：front、side、top 或 iso。</translation>
    </message>
    <message>
        <source>view</source>
        <translation>视图</translation>
    </message>
    <message>
        <source>Bring this dock to the front: %1.</source>
        <translation>将此停靠窗口置于前端：%1。</translation>
    </message>
    <message>
        <source>Evaluate the energy of the base and animal after opening.</source>
        <translation>打开后评估基座和动物的能量。</translation>
    </message>
    <message>
        <source>Run the design (search, refinement, merge) of the base and animal after opening.</source>
        <translation>打开后对基座和动物运行设计（搜索、优化、融合）。</translation>
    </message>
    <message>
        <source>Refinement generations at most for --design.</source>
        <translation>--design 的最大优化代数。</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>After everything else (and before --screenshot), save the project to this file.</source>
        <translation>在其他操作之后（--screenshot 之前），将项目保存到此文件。</translation>
    </message>
    <message>
        <source>Do not restore the saved window layout.</source>
        <translation>不恢复已保存的窗口布局。</translation>
    </message>
    <message>
        <source>Also load plugins from this folder.</source>
        <translation>同时从此文件夹加载插件。</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>目录</translation>
    </message>
    <message>
        <source>A project or mesh file to open.</source>
        <translation>要打开的项目或网格文件。</translation>
    </message>
    <message>
        <source>--generations expects a number from 0 to 100000</source>
        <translation>--generations 需要 0 到 100000 之间的数字</translation>
    </message>
    <message>
        <source>--size expects WIDTHxHEIGHT, e.g. 1440x900</source>
        <translation>--size 需要 宽x高 格式，例如 1440x900</translation>
    </message>
    <message>
        <source>--size must be between 320x240 and 8000x8000</source>
        <translation>--size 必须介于 320x240 和 8000x8000 之间</translation>
    </message>
    <message>
        <source>--color-mode must be segments, vdr, salience or plain</source>
        <translation>--color-mode 必须是 segments、vdr、salience 或 plain</translation>
    </message>
    <message>
        <source>--view must be front, side, top or iso</source>
        <translation>--view 必须是 front、side、top 或 iso</translation>
    </message>
    <message>
        <source>--dock must be one of %1</source>
        <translation>--dock 必须是以下之一：%1</translation>
    </message>
    <message>
        <source>After --design: base-shape control with this base stiffness w_df^b (0 to 10).</source>
        <translation>在 --design 之后：使用此基础刚度 w_df^b（0 到 10）进行基础形状控制。</translation>
    </message>
    <message>
        <source>w</source>
        <translation>w</translation>
    </message>
    <message>
        <source>After --design: set an energy weight, TERM=VALUE (repeatable); the dock re-selects from the cached search.</source>
        <translation>在 --design 之后：设置能量权重，TERM=VALUE（可重复）；面板会从缓存的搜索中重新选择。</translation>
    </message>
    <message>
        <source>term=w</source>
        <translation>term=w</translation>
    </message>
    <message>
        <source>--base-stiffness expects a number from 0 to 10</source>
        <translation>--base-stiffness 需要 0 到 10 之间的数字</translation>
    </message>
    <message>
        <source>--weight expects TERM=VALUE with a value from 0 to 10, e.g. registration=2.5</source>
        <translation>--weight 需要 TERM=VALUE 形式，值在 0 到 10 之间，例如 registration=2.5</translation>
    </message>
    <message>
        <source>--base-stiffness and --weight need --design</source>
        <translation>--base-stiffness 和 --weight 需要与 --design 一起使用</translation>
    </message>
    <message>
        <source>User-interface language: system, en, de or zh_CN.</source>
        <translation>用户界面语言：system、en、de 或 zh_CN。</translation>
    </message>
    <message>
        <source>code</source>
        <translation>代码</translation>
    </message>
</context>
<context>
    <name>zm::gui::BatchDock</name>
    <message>
        <source>Batch</source>
        <translation>批处理</translation>
    </message>
    <message>
        <source>No batch open (File ▸ Open Batch…)</source>
        <translation>未打开批处理（文件 ▸ 打开批处理…）</translation>
    </message>
    <message>
        <source>Sort by %1</source>
        <translation>按 %1 排序</translation>
    </message>
    <message>
        <source>%1: no batch manifest (batch.json) there</source>
        <translation>%1：那里没有批处理清单（batch.json）</translation>
    </message>
    <message>
        <source>%1: %2 pairs, %3 done, %4 failed, %5 pending</source>
        <translation>%1：%2 对，%3 完成，%4 失败，%5 待处理</translation>
    </message>
    <message>
        <source>%1
E %2 · kept %3</source>
        <translation>%1
E %2 · 保留 %3</translation>
    </message>
    <message>
        <source>%1
kernel score %2, coincidence %3, intrusion %4
Double-click to open it as a project</source>
        <translation>%1
核分数 %2，重合 %3，侵入 %4
双击以项目方式打开</translation>
    </message>
    <message>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
</context>
<context>
    <name>zm::gui::LanguageSettings</name>
    <message>
        <source>System (%1)</source>
        <translation>系统（%1）</translation>
    </message>
    <message>
        <source>The translation %1 could not be loaded (%2).</source>
        <translation>无法加载翻译 %1（%2）。</translation>
    </message>
</context>
<context>
    <name>zm::gui::StudioOptions</name>
    <message>
        <source>Zoomorph Studio: computational zoomorphic design (after Duncan et al. 2015).</source>
        <translation>Zoomorph Studio：计算式拟动物造型设计（基于 Duncan 等人 2015 年的工作）。</translation>
    </message>
</context>
<context>
    <name>zm::render</name>
    <message>
        <source>OpenGL was disabled with ZOOMORPH_DISABLE_OPENGL.</source>
        <translation>OpenGL 已通过 ZOOMORPH_DISABLE_OPENGL 禁用。</translation>
    </message>
    <message>
        <source>The Qt platform &quot;%1&quot; provides no OpenGL for widgets. Run on a display (or under xvfb-run).</source>
        <translation>Qt 平台“%1”不为控件提供 OpenGL。请在显示器上（或在 xvfb-run 下）运行。</translation>
    </message>
    <message>
        <source>No OpenGL context could be created.</source>
        <translation>无法创建 OpenGL 上下文。</translation>
    </message>
    <message>
        <source>The OpenGL context could not be made current.</source>
        <translation>无法将 OpenGL 上下文设为当前上下文。</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 is too old: the viewport needs OpenGL %3.%4 (core profile).</source>
        <translation>OpenGL %1.%2 版本过旧：视口需要 OpenGL %3.%4（核心配置）。</translation>
    </message>
</context>
</TS>
