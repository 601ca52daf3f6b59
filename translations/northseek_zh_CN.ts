<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>MainWindow</name>
    <message>
        <source>NorthSeek: run finished</source>
        <translation>NorthSeek：运行完成</translation>
    </message>
    <message>
        <source>NorthSeek: run ended: %1</source>
        <translation>NorthSeek：运行结束：%1</translation>
    </message>
    <message>
        <source>NorthSeek</source>
        <translation>NorthSeek</translation>
    </message>
    <message>
        <source>Raw rate</source>
        <translation>原始角速度</translation>
    </message>
    <message>
        <source>Filtered rate</source>
        <translation>滤波角速度</translation>
    </message>
    <message>
        <source>Table angle</source>
        <translation>转台角度</translation>
    </message>
    <message>
        <source>Phases</source>
        <translation>阶段</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>跟随</translation>
    </message>
    <message>
        <source>Show the whole run as it grows (wheel zoom or drag stops following)</source>
        <translation>随数据增长显示整个运行过程（滚轮缩放或拖动会停止跟随）</translation>
    </message>
    <message>
        <source>Wheel: zoom time · drag: pan · double-click: all</source>
        <translation>滚轮：缩放时间 · 拖动：平移 · 双击：全部</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>航向</translation>
    </message>
    <message>
        <source>Heading convergence</source>
        <translation>航向收敛</translation>
    </message>
    <message>
        <source>Rate vs table angle</source>
        <translation>角速度 vs 转台角度</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Allan 方差</translation>
    </message>
    <message>
        <source>Gyro time</source>
        <translation>陀螺时间</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>消息</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>事件日志</translation>
    </message>
    <message>
        <source>Operator notes: saved in the session (session.json) when the run ends.</source>
        <translation>操作员备注：运行结束时保存到会话中（session.json）。</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>打开会话(&amp;O)…</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>打开会话文件夹</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>Replay a recorded session into the plots</source>
        <translation>将记录的会话回放到图表中</translation>
    </message>
    <message>
        <source>Open gyro &amp;log (CSV)…</source>
        <translation>打开陀螺日志(&amp;L)（CSV）…</translation>
    </message>
    <message>
        <source>Open gyro log</source>
        <translation>打开陀螺日志</translation>
    </message>
    <message>
        <source>Gyro logs (*.csv)</source>
        <translation>陀螺日志 (*.csv)</translation>
    </message>
    <message>
        <source>&amp;Recent sessions</source>
        <translation>最近的会话(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation>导出报告(&amp;E)…</translation>
    </message>
    <message>
        <source>Save &amp;screenshot…</source>
        <translation>保存截图(&amp;S)…</translation>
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
        <source>Could not write %1.</source>
        <translation>无法写入 %1。</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>开始(&amp;S)</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>继续(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Abort</source>
        <translation>中止(&amp;A)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>分析(&amp;A)</translation>
    </message>
    <message>
        <source>N-position &amp;fit</source>
        <translation>N 位置拟合(&amp;F)</translation>
    </message>
    <message>
        <source>F&amp;our-position</source>
        <translation>四位置(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Two-position (paper)</source>
        <translation>二位置（论文）(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Continuous rotation</source>
        <translation>连续旋转(&amp;C)</translation>
    </message>
    <message>
        <source>Re-analyze: %1</source>
        <translation>重新分析：%1</translation>
    </message>
    <message>
        <source>Show raw points in rate vs angle</source>
        <translation>在角速度-角度图中显示原始点</translation>
    </message>
    <message>
        <source>Allan confidence as bars</source>
        <translation>Allan 置信区间显示为误差棒</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>Show the &amp;Allan view</source>
        <translation>显示 Allan 视图(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Theme</source>
        <translation>主题(&amp;T)</translation>
    </message>
    <message>
        <source>Follow the system</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <source>Light</source>
        <translation>浅色</translation>
    </message>
    <message>
        <source>Dark</source>
        <translation>深色</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About NorthSeek</source>
        <translation>关于 NorthSeek(&amp;A)</translation>
    </message>
    <message>
        <source>About NorthSeek</source>
        <translation>关于 NorthSeek</translation>
    </message>
    <message>
        <source>%1
North finding with a MEMS gyroscope on a turntable.</source>
        <translation>%1
基于转台上 MEMS 陀螺仪的寻北。</translation>
    </message>
    <message>
        <source>A run is already going.</source>
        <translation>已有一个运行正在进行。</translation>
    </message>
    <message>
        <source>Plan: %1</source>
        <translation>计划：%1</translation>
    </message>
    <message>
        <source>Cannot create the session folder %1.</source>
        <translation>无法创建会话文件夹 %1。</translation>
    </message>
    <message>
        <source>The run could not start.</source>
        <translation>运行无法启动。</translation>
    </message>
    <message>
        <source>NorthSeek — %1%2</source>
        <translation>NorthSeek — %1%2</translation>
    </message>
    <message>
        <source> (simulated bench)</source>
        <translation>（模拟试验台）</translation>
    </message>
    <message>
        <source>Recording into %1</source>
        <translation>正在记录到 %1</translation>
    </message>
    <message>
        <source>Abort the run</source>
        <translation>中止运行</translation>
    </message>
    <message>
        <source>Abort the run? What was recorded so far stays in the session.</source>
        <translation>中止运行？已记录的数据将保留在会话中。</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>被操作员中止</translation>
    </message>
    <message>
        <source>Finish or abort the run before opening a session.</source>
        <translation>打开会话前请先完成或中止当前运行。</translation>
    </message>
    <message>
        <source>Cannot open %1.</source>
        <translation>无法打开 %1。</translation>
    </message>
    <message>
        <source>NorthSeek — %1 (replay)</source>
        <translation>NorthSeek — %1（回放）</translation>
    </message>
    <message>
        <source>Replaying %1 (%2 samples)</source>
        <translation>正在回放 %1（%2 个采样）</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>dropped %1</source>
        <translation>丢失 %1</translation>
    </message>
    <message>
        <source>position %1/%2</source>
        <translation>位置 %1/%2</translation>
    </message>
    <message>
        <source>position –</source>
        <translation>位置 –</translation>
    </message>
    <message>
        <source>elapsed %1 · remaining %2</source>
        <translation>已用 %1 · 剩余 %2</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>replaying</source>
        <translation>回放中</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>状态：%1</translation>
    </message>
    <message>
        <source>elapsed – · remaining –</source>
        <translation>已用 – · 剩余 –</translation>
    </message>
    <message>
        <source>– Hz</source>
        <translation>– Hz</translation>
    </message>
    <message>
        <source>dropped 0</source>
        <translation>丢失 0</translation>
    </message>
    <message>
        <source>heading %1° ± %2° (1σ)</source>
        <translation>航向 %1° ± %2°（1σ）</translation>
    </message>
    <message>
        <source>no heading</source>
        <translation>无航向</translation>
    </message>
    <message>
        <source>Finished: %1 — %2%3</source>
        <translation>已结束：%1 — %2%3</translation>
    </message>
    <message>
        <source>Finished: %1</source>
        <translation>已结束：%1</translation>
    </message>
    <message>
        <source>This build has no report writer.</source>
        <translation>此版本不包含报告生成器。</translation>
    </message>
    <message>
        <source>Nothing to analyze: run a plan or open a session first.</source>
        <translation>没有可分析的数据：请先运行计划或打开会话。</translation>
    </message>
    <message>
        <source>Re-analysis (%1) failed: %2</source>
        <translation>重新分析（%1）失败：%2</translation>
    </message>
    <message>
        <source>Re-analysis (%1, latitude %2°): heading %3° ± %4° (1σ)</source>
        <translation>重新分析（%1，纬度 %2°）：航向 %3° ± %4°（1σ）</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>导出报告</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>报告已写入 %1</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>退出</translation>
    </message>
    <message>
        <source>A run is going. Abort it and quit? The data so far is kept.</source>
        <translation>正在运行。中止并退出？已有数据将保留。</translation>
    </message>
    <message>
        <source>window closed</source>
        <translation>窗口已关闭</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation>预热</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>转动中</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>稳定中</translation>
    </message>
    <message>
        <source>dwelling</source>
        <translation>驻留测量</translation>
    </message>
    <message>
        <source>computing</source>
        <translation>计算中</translation>
    </message>
    <message>
        <source>done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>done (replay)</source>
        <translation>完成（回放）</translation>
    </message>
    <message>
        <source>Notes saved in the session.</source>
        <translation>备注已保存到会话中。</translation>
    </message>
    <message>
        <source>Notes not saved: %1</source>
        <translation>备注未保存：%1</translation>
    </message>
    <message>
        <source>⚠ Affects the result: %1</source>
        <translation>⚠ 影响结果：%1</translation>
    </message>
    <message>
        <source>see the warning above the plot</source>
        <translation>见上方警告</translation>
    </message>
    <message>
        <source>The notes could not be saved (%1). Quit and lose them?</source>
        <translation>无法保存备注（%1）。退出并丢弃备注？</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>重置布局(&amp;R)</translation>
    </message>
    <message>
        <source>Every panel back in its place, the window fitted to the screen</source>
        <translation>所有面板回到原位，窗口适应屏幕</translation>
    </message>
    <message>
        <source>no session is open to keep them</source>
        <translation>没有打开的会话可以保存它们</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>无法读取 %1</translation>
    </message>
    <message>
        <source>%1 is not a session file</source>
        <translation>%1 不是会话文件</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>无法写入 %1</translation>
    </message>
    <message>
        <source>state</source>
        <comment>event kind</comment>
        <translation>状态</translation>
    </message>
    <message>
        <source>move</source>
        <comment>event kind</comment>
        <translation>移动</translation>
    </message>
    <message>
        <source>position</source>
        <comment>event kind</comment>
        <translation>位置</translation>
    </message>
    <message>
        <source>fault</source>
        <comment>event kind</comment>
        <translation>故障</translation>
    </message>
    <message>
        <source>recovery</source>
        <comment>event kind</comment>
        <translation>恢复</translation>
    </message>
    <message>
        <source>estimate</source>
        <comment>event kind</comment>
        <translation>估计</translation>
    </message>
    <message>
        <source>info</source>
        <comment>event kind</comment>
        <translation>信息</translation>
    </message>
    <message>
        <source>error</source>
        <comment>event kind</comment>
        <translation>错误</translation>
    </message>
    <message>
        <source>Static run: no heading</source>
        <translation>静态运行：无航向</translation>
    </message>
    <message>
        <source>No heading: %1</source>
        <translation>无航向：%1</translation>
    </message>
    <message>
        <source>No heading</source>
        <translation>无航向</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>Turntable console</source>
        <translation>转台控制台</translation>
    </message>
    <message>
        <source>Gyro console</source>
        <translation>陀螺控制台</translation>
    </message>
    <message>
        <source>Manual control</source>
        <translation>手动控制</translation>
    </message>
    <message>
        <source>manual turntable: %1</source>
        <translation>手动转台：%1</translation>
    </message>
    <message>
        <source>console %1 %2 %3</source>
        <translation>控制台 %1 %2 %3</translation>
    </message>
    <message>
        <source>A run holds the devices&apos; ports until it ends.</source>
        <translation>运行结束前，设备端口由运行占用。</translation>
    </message>
    <message>
        <source>(more lines before the run are in the window&apos;s event log only)</source>
        <translation>（运行前的更多行仅在窗口的事件日志中）</translation>
    </message>
    <message>
        <source>before the run: %1</source>
        <translation>运行前：%1</translation>
    </message>
    <message>
        <source>Session &amp;browser…</source>
        <translation>会话浏览器(&amp;B)…</translation>
    </message>
    <message>
        <source>Save noise model as &amp;sensor file…</source>
        <translation>将噪声模型保存为传感器文件(&amp;S)…</translation>
    </message>
    <message>
        <source>Save sensor file</source>
        <translation>保存传感器文件</translation>
    </message>
    <message>
        <source>Sensor files (*.json)</source>
        <translation>传感器文件 (*.json)</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>手册(&amp;M)</translation>
    </message>
    <message>
        <source>this run has no fitted noise model yet</source>
        <translation>本次运行尚无拟合的噪声模型</translation>
    </message>
    <message>
        <source>this run</source>
        <translation>本次运行</translation>
    </message>
    <message>
        <source>Noise model fitted to the Allan deviation of %1%2</source>
        <translation>拟合 %1 的 Allan 偏差得到的噪声模型%2</translation>
    </message>
    <message>
        <source> (not resolved, 0 here: %1)</source>
        <translation>（未分辨，此处为 0：%1）</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>%1 was written but does not load: %2</source>
        <translation>%1 已写入但无法加载：%2</translation>
    </message>
    <message>
        <source>Sensor file %1 saved and chosen for the gyro.</source>
        <translation>传感器文件 %1 已保存并选用于陀螺。</translation>
    </message>
    <message>
        <source>%1 %2 %3 (not resolved: upper limit)</source>
        <translation>%1 %2 %3（未分辨：上限）</translation>
    </message>
</context>
<context>
    <name>ManualViewer</name>
    <message>
        <source>NorthSeek manual</source>
        <translation>NorthSeek 手册</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Session &lt;b&gt;%1&lt;/b&gt; &amp;#160;·&amp;#160; %2 &amp;#160;·&amp;#160; report generated %3</source>
        <translation>会话 &lt;b&gt;%1&lt;/b&gt; &amp;#160;·&amp;#160; %2 &amp;#160;·&amp;#160; 报告生成于 %3</translation>
    </message>
    <message>
        <source>date not recorded</source>
        <translation>未记录日期</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>Operator notes</source>
        <translation>操作员备注</translation>
    </message>
    <message>
        <source>none</source>
        <comment>operator notes</comment>
        <translation>无</translation>
    </message>
    <message>
        <source>Notes on this report</source>
        <translation>关于本报告的说明</translation>
    </message>
    <message>
        <source>NorthSeek · %1 · session %2</source>
        <translation>NorthSeek · %1 · 会话 %2</translation>
    </message>
    <message>
        <source>page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
    <message>
        <source>quantization</source>
        <translation>量化噪声</translation>
    </message>
    <message>
        <source>angle random walk</source>
        <translation>角度随机游走</translation>
    </message>
    <message>
        <source>bias instability</source>
        <translation>零偏不稳定性</translation>
    </message>
    <message>
        <source>rate random walk</source>
        <translation>速率随机游走</translation>
    </message>
    <message>
        <source>rate ramp</source>
        <translation>速率斜坡</translation>
    </message>
    <message>
        <source>%1 %2 %3 (not resolved: upper limit)</source>
        <translation>%1 %2 %3（未分辨：上限）</translation>
    </message>
    <message>
        <source>recomputed</source>
        <translation>重新计算</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>ARW %1&amp;#160;&amp;#160; bias instability %2</source>
        <translation>ARW %1&amp;#160;&amp;#160; 零偏不稳定性 %2</translation>
    </message>
    <message>
        <source>Static recording: this report is the noise characterization of the gyro (Allan deviation and IEEE Std 952 noise terms below). No heading is computed.</source>
        <translation>静态记录：本报告为陀螺仪的噪声特性分析（Allan 偏差及下方的 IEEE Std 952 噪声项）。不计算航向。</translation>
    </message>
    <message>
        <source>No noise model: %1</source>
        <translation>无噪声模型：%1</translation>
    </message>
    <message>
        <source>No heading</source>
        <translation>无航向</translation>
    </message>
    <message>
        <source>method: %1</source>
        <translation>方法：%1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Heading %1°</source>
        <translation>航向 %1°</translation>
    </message>
    <message>
        <source>± %1° (1σ)</source>
        <translation>± %1°（1σ）</translation>
    </message>
    <message>
        <source>95 % interval %1°</source>
        <translation>95 % 区间 %1°</translation>
    </message>
    <message>
        <source>Heading: azimuth of the gyro&apos;s sensitive axis at table angle 0, clockwise from true north (METHOD.md §1). σ is the estimator&apos;s 1-sigma; the interval is the 95 % interval.</source>
        <translation>航向：转台角度为 0 时陀螺仪敏感轴的方位角，自真北顺时针计（METHOD.md §1）。σ 为估计器的 1σ；区间为 95 % 区间。</translation>
    </message>
    <message>
        <source>All methods on the same data</source>
        <translation>同一数据上的所有方法</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>Heading (deg)</source>
        <translation>航向（°）</translation>
    </message>
    <message>
        <source>σ (deg)</source>
        <translation>σ（°）</translation>
    </message>
    <message>
        <source>95 % interval (deg)</source>
        <translation>95 % 区间（°）</translation>
    </message>
    <message>
        <source>Amplitude (deg/h)</source>
        <translation>幅值（°/h）</translation>
    </message>
    <message>
        <source>Implied latitude (deg)</source>
        <translation>推算纬度（°）</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>not available: %1</source>
        <translation>不可用：%1</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>未记录</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>%1° N</source>
        <translation>北纬 %1°</translation>
    </message>
    <message>
        <source>%1° S</source>
        <translation>南纬 %1°</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>identity %1</source>
        <translation>标识 %1</translation>
    </message>
    <message>
        <source>protocol %1</source>
        <translation>协议 %1</translation>
    </message>
    <message>
        <source>port %1</source>
        <translation>端口 %1</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>Simulated heading</source>
        <translation>模拟航向</translation>
    </message>
    <message>
        <source>%1° (the truth of this simulated run)</source>
        <translation>%1°（本次模拟运行的真值）</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>采样率</translation>
    </message>
    <message>
        <source>%1 Hz (%2 samples)</source>
        <translation>%1 Hz（%2 个样本）</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>End</source>
        <translation>结束</translation>
    </message>
    <message>
        <source>Recorded with</source>
        <translation>记录软件</translation>
    </message>
    <message>
        <source>Report made with</source>
        <translation>报告生成软件</translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation>诊断</translation>
    </message>
    <message>
        <source>Fitted amplitude %1%2 deg/h; expected Earth rate at %3° latitude ω&lt;sub&gt;e&lt;/sub&gt; cos φ = %4 deg/h (ratio %5).</source>
        <translation>拟合幅值 %1%2 °/h；纬度 %3° 处的预期地球自转角速率 ω&lt;sub&gt;e&lt;/sub&gt; cos φ = %4 °/h（比值 %5）。</translation>
    </message>
    <message>
        <source>Latitude implied by the amplitude: %1° (recorded %2°).</source>
        <translation>由幅值推算的纬度：%1°（记录值 %2°）。</translation>
    </message>
    <message>
        <source>The amplitude exceeds the Earth rate: no latitude is implied (check the scale factor).</source>
        <translation>幅值超过地球自转角速率：无法推算纬度（请检查标度因数）。</translation>
    </message>
    <message>
        <source>Simulated run: the heading error is %1° = %2 σ.</source>
        <translation>模拟运行：航向误差为 %1° = %2 σ。</translation>
    </message>
    <message>
        <source>Fitted bias %1 deg/h.</source>
        <translation>拟合零偏 %1 °/h。</translation>
    </message>
    <message>
        <source>Per-position means (%1)</source>
        <translation>各位置均值（%1）</translation>
    </message>
    <message>
        <source>Table angle (deg)</source>
        <translation>转台角度（°）</translation>
    </message>
    <message>
        <source>Mean rate (deg/h)</source>
        <translation>平均角速率（°/h）</translation>
    </message>
    <message>
        <source>Std. error (deg/h)</source>
        <translation>标准误差（°/h）</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>Residual (deg/h)</source>
        <translation>残差（°/h）</translation>
    </message>
    <message>
        <source>Allan noise terms</source>
        <translation>Allan 噪声项</translation>
    </message>
    <message>
        <source>No Allan noise model: %1</source>
        <translation>无 Allan 噪声模型：%1</translation>
    </message>
    <message>
        <source>Term (IEEE Std 952)</source>
        <translation>噪声项（IEEE Std 952）</translation>
    </message>
    <message>
        <source>Value (1σ)</source>
        <translation>数值（1σ）</translation>
    </message>
    <message>
        <source>, fit good</source>
        <translation>，拟合良好</translation>
    </message>
    <message>
        <source>, fit widened</source>
        <translation>，拟合已放宽</translation>
    </message>
    <message>
        <source> (every σ widened by %1)</source>
        <translation>（每个 σ 放大 %1 倍）</translation>
    </message>
    <message>
        <source>Whole-curve weighted fit of AVAR(τ) = Σ C&lt;sub&gt;n&lt;/sub&gt; τ&lt;sup&gt;n&lt;/sup&gt; to the %1 curve (%2 samples); χ²/dof = %3%4.%5</source>
        <translation>对整条 %1 曲线（%2 个样本）加权拟合 AVAR(τ) = Σ C&lt;sub&gt;n&lt;/sub&gt; τ&lt;sup&gt;n&lt;/sup&gt;；χ²/自由度 = %3%4。%5</translation>
    </message>
    <message>
        <source>Faults and recoveries</source>
        <translation>故障与恢复</translation>
    </message>
    <message>
        <source>No faults were logged (%1 events in events.csv).</source>
        <translation>未记录任何故障（events.csv 中共 %1 条事件）。</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>时间（s）</translation>
    </message>
    <message>
        <source>Wall clock</source>
        <translation>挂钟时间</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>What happened</source>
        <translation>发生了什么</translation>
    </message>
    <message>
        <source>position %1: %2</source>
        <translation>位置 %1：%2</translation>
    </message>
    <message>
        <source>%1 events in events.csv in all.</source>
        <translation>events.csv 中共 %1 条事件。</translation>
    </message>
    <message>
        <source>%1, %2 UTC</source>
        <comment>date, time</comment>
        <translation>%1 %2 UTC</translation>
    </message>
    <message>
        <source>fit</source>
        <comment>method</comment>
        <translation>拟合</translation>
    </message>
    <message>
        <source>four-position</source>
        <comment>method</comment>
        <translation>四位置</translation>
    </message>
    <message>
        <source>two-position</source>
        <comment>method</comment>
        <translation>二位置</translation>
    </message>
    <message>
        <source>Kalman</source>
        <comment>method</comment>
        <translation>卡尔曼</translation>
    </message>
    <message>
        <source>continuous</source>
        <comment>method</comment>
        <translation>连续旋转</translation>
    </message>
    <message>
        <source>fit (N-position least squares)</source>
        <translation>拟合（N 位置最小二乘）</translation>
    </message>
    <message>
        <source>four-position (atan2)</source>
        <translation>四位置（atan2）</translation>
    </message>
    <message>
        <source>two-position (arccos, paper eq. 9)</source>
        <translation>二位置（arccos，论文式 9）</translation>
    </message>
    <message>
        <source>Kalman (state-space)</source>
        <translation>卡尔曼（状态空间）</translation>
    </message>
    <message>
        <source>continuous rotation</source>
        <translation>连续旋转</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>%1 h</source>
        <translation>%1 h</translation>
    </message>
    <message>
        <source>Simulated bench</source>
        <translation>模拟试验台</translation>
    </message>
    <message>
        <source>Rate versus time</source>
        <translation>角速率随时间变化</translation>
    </message>
    <message>
        <source>Raw gyro rate and the rate after the paper&apos;s filter (%1)%2.</source>
        <translation>陀螺原始角速率及经论文滤波器（%1）处理后的角速率%2。</translation>
    </message>
    <message>
        <source>none</source>
        <comment>filter</comment>
        <translation>无</translation>
    </message>
    <message>
        <source>; table angle on the right axis, move / settle / dwell phases shaded</source>
        <translation>；右轴为转台角度，移动/稳定/驻留阶段以阴影标出</translation>
    </message>
    <message>
        <source>Rate versus table angle</source>
        <translation>角速率随转台角度变化</translation>
    </message>
    <message>
        <source>Per-position means (95 % error bars) against the fitted sinusoid w = A cos(ψ + θ) + b of the %1 method; residuals below.</source>
        <translation>各位置均值（95 % 误差棒）与%1方法拟合的正弦曲线 w = A cos(ψ + θ) + b 的对比；下方为残差。</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Allan 偏差</translation>
    </message>
    <message>
        <source>%1%2 with its %3 % confidence interval%4.</source>
        <translation>%1%2 及其 %3 % 置信区间%4。</translation>
    </message>
    <message>
        <source> of the rate less the fitted Earth-rate model</source>
        <translation>（角速率减去拟合的地球自转角速率模型）</translation>
    </message>
    <message>
        <source>, the fitted noise model and its terms</source>
        <translation>，以及拟合的噪声模型及其各项</translation>
    </message>
    <message>
        <source> (no noise model could be fitted)</source>
        <translation>（无法拟合噪声模型）</translation>
    </message>
    <message>
        <source>Heading convergence</source>
        <translation>航向收敛</translation>
    </message>
    <message>
        <source>Heading ± 1σ from the positions so far (fit), and σ against the planner&apos;s prediction for this plan%1.</source>
        <translation>由目前各位置（拟合）得到的航向 ± 1σ，以及 σ 与规划器对本计划预测值的对比%1。</translation>
    </message>
    <message>
        <source> (no noise model for a prediction)</source>
        <translation>（无可用于预测的噪声模型）</translation>
    </message>
    <message>
        <source>positions %1 deg</source>
        <translation>位置 %1°</translation>
    </message>
    <message>
        <source>%1 positions</source>
        <translation>%1 个位置</translation>
    </message>
    <message>
        <source>dwell %1 s</source>
        <translation>驻留 %1 s</translation>
    </message>
    <message>
        <source>settle %1 s</source>
        <translation>稳定 %1 s</translation>
    </message>
    <message>
        <source>%1 sweep(s)</source>
        <translation>%1 轮</translation>
    </message>
    <message>
        <source>order forward</source>
        <translation>顺序：正向</translation>
    </message>
    <message>
        <source>order forward then back</source>
        <translation>顺序：先正向后反向</translation>
    </message>
    <message>
        <source>order %1</source>
        <translation>顺序：%1</translation>
    </message>
    <message>
        <source>rotation %1 deg/s</source>
        <translation>旋转 %1 °/s</translation>
    </message>
    <message>
        <source>%1 revolutions</source>
        <translation>%1 圈</translation>
    </message>
    <message>
        <source>duration %1 s</source>
        <translation>时长 %1 s</translation>
    </message>
    <message>
        <source>warm-up %1 s</source>
        <translation>预热 %1 s</translation>
    </message>
    <message>
        <source>North-finding report</source>
        <translation>寻北报告</translation>
    </message>
    <message>
        <source>Gyro noise characterization</source>
        <translation>陀螺仪噪声特性</translation>
    </message>
    <message>
        <source>paper filter (eq. 3-6)</source>
        <translation>论文滤波器（式 3-6）</translation>
    </message>
    <message>
        <source>The session has no events.csv.</source>
        <translation>该会话没有 events.csv。</translation>
    </message>
    <message>
        <source>The event log could not be read: %1</source>
        <translation>无法读取事件日志：%1</translation>
    </message>
    <message>
        <source>A damaged event log row was left out: %1</source>
        <translation>已略过一行损坏的事件日志：%1</translation>
    </message>
    <message>
        <source>The samples could not be read: %1</source>
        <translation>无法读取样本：%1</translation>
    </message>
    <message>
        <source>A damaged sample row was left out: %1</source>
        <translation>已略过一行损坏的样本：%1</translation>
    </message>
    <message>
        <source>The samples could not be re-analysed: %1</source>
        <translation>无法重新分析样本：%1</translation>
    </message>
    <message>
        <source>Re-analysis of samples.csv with %1 gives %2° ± %3°, the session recorded %4° ± %5°.</source>
        <translation>用%1重新分析 samples.csv 得到 %2° ± %3°，会话记录为 %4° ± %5°。</translation>
    </message>
    <message>
        <source>session.json still says &quot;running&quot;: the recording did not close (crash or still in progress); the report shows what is there.</source>
        <translation>session.json 仍显示 “running”：记录未正常关闭（崩溃或仍在进行）；报告显示现有内容。</translation>
    </message>
    <message>
        <source>Residual of the rotation samples about the fitted Earth-rate model (bias + c cos θ − s sin θ + drift).</source>
        <translation>旋转样本相对拟合的地球自转角速率模型（零偏 + c cos θ − s sin θ + 漂移）的残差。</translation>
    </message>
    <message>
        <source>Residual of the dwell samples about the fitted Earth-rate model (bias + c cos θ − s sin θ and its drift terms), %1 dwells in time order with moves and settling left out: unlike removing each dwell&apos;s mean, this keeps the bias instability in the curve.</source>
        <translation>驻留样本相对拟合的地球自转角速率模型（零偏 + c cos θ − s sin θ 及其漂移项）的残差，%1 次驻留按时间顺序排列，略去移动和稳定阶段：与逐次减去每次驻留均值不同，这样曲线中保留了零偏不稳定性。</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>four-position</source>
        <translation>四位置</translation>
    </message>
    <message>
        <source>two-position</source>
        <translation>二位置</translation>
    </message>
    <message>
        <source>kalman</source>
        <translation>卡尔曼</translation>
    </message>
    <message>
        <source>continuous</source>
        <translation>连续旋转</translation>
    </message>
    <message>
        <source>Gyro axes fused into one heading: %1.</source>
        <translation>融合为一个航向的陀螺轴：%1。</translation>
    </message>
    <message>
        <source>Table tilt %1 ± %2° toward azimuth %3 ± %4°</source>
        <translation>转台倾斜 %1 ± %2°，朝向方位角 %3 ± %4°</translation>
    </message>
    <message>
        <source>Table tilt %1 ± %2° (within its noise: no direction)</source>
        <translation>转台倾斜 %1 ± %2°（在噪声范围内：无方向）</translation>
    </message>
    <message>
        <source>levelled: the heading is corrected by %1 ± %2°.</source>
        <translation>已调平：航向已修正 %1 ± %2°。</translation>
    </message>
    <message>
        <source>not levelled: levelling would correct the heading by %1°.</source>
        <translation>未调平：调平将使航向修正 %1°。</translation>
    </message>
    <message>
        <source>Latitude implied by the vertical gyro: %1 ± %2°.</source>
        <translation>由垂直陀螺推算的纬度：%1 ± %2°。</translation>
    </message>
</context>
<context>
    <name>SessionBrowser</name>
    <message>
        <source>static (Allan deviation)</source>
        <translation>静态（Allan 偏差）</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>无结果</translation>
    </message>
    <message>
        <source>no heading: %1</source>
        <translation>无航向：%1</translation>
    </message>
    <message>
        <source>%1 ± %2 (%3)</source>
        <translation>%1 ± %2（%3）</translation>
    </message>
    <message>
        <source>  %1: %2 ± %3 (1σ)</source>
        <translation>  %1：%2 ± %3（1σ）</translation>
    </message>
    <message>
        <source>  %1: no heading (%2)</source>
        <translation>  %1：无航向（%2）</translation>
    </message>
    <message>
        <source>no result yet</source>
        <translation>尚无结果</translation>
    </message>
    <message>
        <source>Against %1:</source>
        <translation>与 %1 比较：</translation>
    </message>
    <message>
        <source>  %1: no heading to compare</source>
        <translation>  %1：没有可比较的航向</translation>
    </message>
    <message>
        <source>  %1: %2 − %3 = %4 ± %5 (%6 σ)</source>
        <translation>  %1：%2 − %3 = %4 ± %5（%6 σ）</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <source>Select two or more sessions and press Compare.</source>
        <translation>选择两个或更多会话，然后按“比较”。</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>比较</translation>
    </message>
</context>
<context>
    <name>northseek::io</name>
    <message>
        <source>disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>正在重连</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
</context>
<context>
    <name>northseek::widgets</name>
    <message>
        <source>Static: the table stays put for %1 s (Allan deviation and noise model, no heading)</source>
        <translation>静态：转台静止 %1 s（Allan 偏差和噪声模型，无航向）</translation>
    </message>
    <message>
        <source>Continuous rotation at %1 °/s for %2 revolutions</source>
        <translation>以 %1 °/s 连续旋转 %2 圈</translation>
    </message>
    <message>
        <source>%1 positions (%2), %3 s each, %4 sweep(s) %5</source>
        <translation>%1 个位置（%2），每个 %3 s，%4 轮 %5</translation>
    </message>
    <message>
        <source>forward then back</source>
        <translation>先正向后反向</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>正向</translation>
    </message>
    <message>
        <source>; settle %1 s</source>
        <translation>；稳定 %1 s</translation>
    </message>
    <message>
        <source>; warm-up %1 s</source>
        <translation>；预热 %1 s</translation>
    </message>
    <message>
        <source>; stops once 1σ ≤ %1°</source>
        <translation>；1σ ≤ %1° 时停止</translation>
    </message>
    <message>
        <source>A static run gives no heading: its result is the sensor&apos;s noise (ARW, bias instability).</source>
        <translation>静态运行不给出航向：其结果是传感器的噪声（ARW、零偏不稳定性）。</translation>
    </message>
    <message>
        <source>Two positions: the heading needs the latitude and the scale factor exactly and cannot tell east from west (the mirror heading fits as well); for comparison only.</source>
        <translation>二位置：航向需要精确的纬度和标度因数，且无法区分东西（镜像航向同样符合）；仅供比较。</translation>
    </message>
    <message>
        <source>Fewer than two distinct positions: no heading can be computed.</source>
        <translation>不同位置少于两个：无法计算航向。</translation>
    </message>
    <message>
        <source>One forward sweep of %1 dwells: a bias that drifts during the sweep moves the heading (up to 1.4° per deg/h of bias change at 29.5° N) and too few dwells are left to fit the drift; forward then back cancels it.</source>
        <translation>一次正向扫描共 %1 次驻留：扫描期间漂移的零偏会使航向偏移（在北纬 29.5° 每 °/h 零偏变化最多 1.4°），且剩余驻留太少无法拟合漂移；往返顺序可将其抵消。</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::AllanPlot</name>
    <message>
        <source>Cluster time τ (s)</source>
        <translation>相关时间 τ（s）</translation>
    </message>
    <message>
        <source>Allan deviation %1 (°/h)</source>
        <translation>Allan 标准差 %1（°/h）</translation>
    </message>
    <message>
        <source>Measured %1</source>
        <translation>实测 %1</translation>
    </message>
    <message>
        <source>Measured %1 ± CI</source>
        <translation>实测 %1 ± 置信区间</translation>
    </message>
    <message>
        <source>Confidence interval</source>
        <translation>置信区间</translation>
    </message>
    <message>
        <source>Fitted noise model</source>
        <translation>拟合噪声模型</translation>
    </message>
    <message>
        <source>Quantization (slope −1)</source>
        <translation>量化噪声（斜率 −1）</translation>
    </message>
    <message>
        <source>Angle random walk (−1/2)</source>
        <translation>角度随机游走（−1/2）</translation>
    </message>
    <message>
        <source>Bias instability (0)</source>
        <translation>零偏不稳定性（0）</translation>
    </message>
    <message>
        <source>Rate random walk (+1/2)</source>
        <translation>角速率随机游走（+1/2）</translation>
    </message>
    <message>
        <source>Rate ramp (+1)</source>
        <translation>速率斜坡（+1）</translation>
    </message>
    <message>
        <source>%1 %2 %3 (not resolved: upper limit)</source>
        <translation>%1 %2 %3（未分辨：上限）</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::AnalysisText</name>
    <message>
        <source>no Earth-rate signal: the fitted amplitude %1 deg/h is %2 times its noise (%3 deg/h), below the %4 that 99 % of runs without any signal stay under; is the sensitive axis vertical, the table not turning, the gyro saturated, or the run too short for this gyro?</source>
        <translation>无地球自转角速率信号：拟合幅值 %1 °/h 仅为其噪声（%3 °/h）的 %2 倍，低于 99 % 的无信号运行不会超过的 %4；敏感轴是否竖直、转台是否未转动、陀螺仪是否饱和，或本次运行对该陀螺仪而言过短？</translation>
    </message>
    <message>
        <source>the fitted amplitude %1 +- %2 deg/h is not the Earth rate at latitude %3 deg (%4 deg/h): wrong latitude or scale factor, a saturated or tilted gyro, or bias wander between dwells posing as signal</source>
        <translation>拟合幅值 %1 ± %2 °/h 不是纬度 %3° 处的地球自转角速率（%4 °/h）：纬度或标度因数错误、陀螺仪饱和或倾斜，或驻留之间的零偏漂移被误当作信号</translation>
    </message>
    <message>
        <source>no dwell data (no samples with phase dwell or a constant table angle)</source>
        <translation>无驻留数据（没有阶段为驻留或转台角度恒定的样本）</translation>
    </message>
    <message>
        <source>two-position needs the standard error of each dwell (at least 2 samples each)</source>
        <translation>二位置法需要每次驻留的标准误差（每次至少 2 个样本）</translation>
    </message>
    <message>
        <source>continuous rotation needs at least one revolution of the table (got %1)</source>
        <translation>连续旋转至少需要转台旋转一整圈（实际 %1）</translation>
    </message>
    <message>
        <source>sigma %1 deg is large: the interval is only approximate</source>
        <translation>sigma %1° 较大：区间仅为近似值</translation>
    </message>
    <message>
        <source>two-position cannot tell east from west: %1 deg is equally consistent</source>
        <translation>二位置法无法区分东西：%1° 同样符合</translation>
    </message>
    <message>
        <source>fitted %1 points</source>
        <translation>拟合了 %1 个点</translation>
    </message>
    <message>
        <source>%1 points below tau = %2 s excluded (flatter than white noise: on-chip filtering)</source>
        <translation>排除了 tau = %2 s 以下的 %1 个点（比白噪声更平缓：片上滤波）</translation>
    </message>
    <message>
        <source>%1 held at the curve&apos;s own bound (C tau^n &lt;= AVAR at every point)</source>
        <translation>%1 保持在曲线自身的界限上（每个点上 C tau^n &lt;= AVAR）</translation>
    </message>
    <message>
        <source>chi2/dof %1: the IEEE 952 terms do not describe this curve within its noise, every sigma widened by %2</source>
        <translation>chi2/自由度 %1：IEEE 952 噪声项无法在其噪声范围内描述这条曲线，每个 sigma 放大 %2 倍</translation>
    </message>
    <message>
        <source>the curve has %1 usable points (with confidence intervals); need 3</source>
        <translation>曲线只有 %1 个可用点（带置信区间）；至少需要 3 个</translation>
    </message>
    <message>
        <source>no non-negative combination of the five IEEE 952 terms fits this curve</source>
        <translation>五个 IEEE 952 噪声项的任何非负组合都无法拟合这条曲线</translation>
    </message>
    <message>
        <source>the IEEE 952 model is defined for the Allan variance: fit an oadev, adev or totdev curve</source>
        <translation>IEEE 952 模型是针对 Allan 方差定义的：请拟合 oadev、adev 或 totdev 曲线</translation>
    </message>
    <message>
        <source>needs exactly two positions</source>
        <translation>需要恰好两个位置</translation>
    </message>
    <message>
        <source>the method gave none</source>
        <translation>该方法未给出结果</translation>
    </message>
    <message>
        <source>no method could be computed from this session</source>
        <translation>无法从该会话计算任何方法</translation>
    </message>
    <message>
        <source>no samples</source>
        <translation>无样本</translation>
    </message>
    <message>
        <source>the linear drift term costs %1 % in sigma on this plan (%2 deg without it); a forward-then-back order avoids that cost</source>
        <translation>在此计划上线性漂移项使 sigma 增加 %1 %（不含该项时为 %2°）；往返顺序可避免这一代价</translation>
    </message>
    <message>
        <source>drift not modelled: a linear bias drift of 1 deg/h would shift this heading by %1 deg on this plan (use drift linear or a forward-then-back order)</source>
        <translation>未对漂移建模：在此计划上 1 °/h 的线性零偏漂移会使航向偏移 %1°（请使用线性漂移项或往返顺序）</translation>
    </message>
    <message>
        <source>residuals exceed the white noise of the dwells: sigma uses a bias instability of %1 deg/h fitted to them</source>
        <translation>残差超过驻留的白噪声：sigma 使用据此拟合的 %1 °/h 零偏不稳定性</translation>
    </message>
    <message>
        <source>residuals are %1 x larger than the noise model predicts (chi2 %2 on %3 dof): sigma widened %4 x</source>
        <translation>残差比噪声模型预测大 %1 倍（chi2 %2，自由度 %3）：sigma 放大 %4 倍</translation>
    </message>
    <message>
        <source>x axis alone: %1</source>
        <translation>仅 x 轴：%1</translation>
    </message>
    <message>
        <source>y axis alone: %1</source>
        <translation>仅 y 轴：%1</translation>
    </message>
    <message>
        <source>the %1 and %2 axes disagree by %3 deg (%4 sigma): one axis is disturbed, or the axes are not at the azimuths assumed (a mounting error inside the IMU)</source>
        <translation>%1 轴与 %2 轴相差 %3°（%4 sigma）：某个轴受到干扰，或各轴不在假定的方位角上（IMU 内部安装误差）</translation>
    </message>
    <message>
        <source>not levelled (--level off): the table tilt of %1 deg would move this heading by %2 deg</source>
        <translation>未调平（--level off）：%1° 的转台倾斜会使该航向偏移 %2°</translation>
    </message>
    <message>
        <source>the vertical gyro implies latitude %1 +- %2 deg, not %3: a wrong latitude, or a z-axis bias of about %4 deg/h (turning about z cannot separate it)</source>
        <translation>垂直陀螺推算的纬度为 %1 ± %2°，而非 %3：纬度错误，或 z 轴零偏约 %4 °/h（绕 z 轴旋转无法将其分离）</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::BubbleLevel</name>
    <message>
        <source>Tilt: %1</source>
        <translation>倾斜：%1</translation>
    </message>
    <message>
        <source>Tilt %1</source>
        <translation>倾斜 %1</translation>
    </message>
    <message>
        <source>no direction (the tilt is within its noise)</source>
        <translation>无方向（倾斜在噪声范围内）</translation>
    </message>
    <message>
        <source>toward %1</source>
        <translation>朝向 %1</translation>
    </message>
    <message>
        <source>Levelled: heading moved %1°</source>
        <translation>已调平：航向修正 %1°</translation>
    </message>
    <message>
        <source>Not levelled: levelling would move the heading %1°</source>
        <translation>未调平：调平将使航向改变 %1°</translation>
    </message>
    <message>
        <source>Tilt of the table axis from the accelerometers. North (the red notch) is up; the bubble sits toward the azimuth the axis&apos; top end leans to, %1° at the rim.</source>
        <translation>由加速度计测得的转台轴倾斜。北（红色刻痕）朝上；气泡偏向轴顶端倾斜的方位，边缘处为 %1°。</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::CompassDial</name>
    <message>
        <source>Heading %1°</source>
        <translation>航向 %1°</translation>
    </message>
    <message>
        <source>σ = %1° (1σ)</source>
        <translation>σ = %1°（1σ）</translation>
    </message>
    <message>
        <source>95 %: any direction</source>
        <translation>95 %：任意方向</translation>
    </message>
    <message>
        <source>95 %: %1° … %2°</source>
        <translation>95 %：%1° … %2°</translation>
    </message>
    <message>
        <source>N</source>
        <translation>北</translation>
    </message>
    <message>
        <source>E</source>
        <translation>东</translation>
    </message>
    <message>
        <source>S</source>
        <translation>南</translation>
    </message>
    <message>
        <source>W</source>
        <translation>西</translation>
    </message>
    <message>
        <source>No heading yet</source>
        <translation>尚无航向</translation>
    </message>
    <message>
        <source>Waiting for data</source>
        <translation>等待数据</translation>
    </message>
    <message>
        <source>was %1° by %2</source>
        <translation>原为 %1°（%2）</translation>
    </message>
    <message>
        <source>N-position fit</source>
        <translation>N 位置拟合</translation>
    </message>
    <message>
        <source>two-position method</source>
        <translation>二位置法</translation>
    </message>
    <message>
        <source>four-position method</source>
        <translation>四位置法</translation>
    </message>
    <message>
        <source>Kalman filter</source>
        <translation>卡尔曼滤波</translation>
    </message>
    <message>
        <source>continuous rotation</source>
        <translation>连续旋转</translation>
    </message>
    <message>
        <source>by the %1</source>
        <translation>采用%1</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::DevicePanel</name>
    <message>
        <source>Simulated bench</source>
        <translation>模拟试验台</translation>
    </message>
    <message>
        <source>Hardware</source>
        <translation>硬件</translation>
    </message>
    <message>
        <source>A simulated turntable and gyro on pseudo-terminals, speaking the real protocols.</source>
        <translation>在伪终端上模拟的转台和陀螺，使用真实协议通信。</translation>
    </message>
    <message>
        <source>Noise model of the gyro: simulated on the bench, used by the planner, and recorded with the session, whose estimates weigh the dwells by it.</source>
        <translation>陀螺噪声模型：用于试验台仿真和规划器，并随会话记录，会话的估计据此对各驻留位置加权。</translation>
    </message>
    <message>
        <source>Sensor file…</source>
        <translation>传感器文件…</translation>
    </message>
    <message>
        <source>Gyro sensor file</source>
        <translation>陀螺传感器文件</translation>
    </message>
    <message>
        <source>Sensor or Allan JSON (*.json);;All files (*)</source>
        <translation>传感器或 Allan JSON (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Gyro noise model:</source>
        <translation>陀螺噪声模型：</translation>
    </message>
    <message>
        <source>Simulated seconds per wall-clock second.</source>
        <translation>每个真实秒对应的模拟秒数。</translation>
    </message>
    <message>
        <source>Turntable protocol:</source>
        <translation>转台协议：</translation>
    </message>
    <message>
        <source>Gyro protocol:</source>
        <translation>陀螺协议：</translation>
    </message>
    <message>
        <source>True heading:</source>
        <translation>真实航向：</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <source>Speed-up:</source>
        <translation>加速倍数：</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation>重新列出串口</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>协议：</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>端口：</translation>
    </message>
    <message>
        <source>Baud:</source>
        <translation>波特率：</translation>
    </message>
    <message>
        <source>Gyro</source>
        <translation>陀螺</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>from the device</source>
        <translation>由设备决定</translation>
    </message>
    <message>
        <source>Output rate:</source>
        <translation>输出速率：</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Turntable:</source>
        <translation>转台：</translation>
    </message>
    <message>
        <source>Gyro:</source>
        <translation>陀螺：</translation>
    </message>
    <message>
        <source>Stream:</source>
        <translation>数据流：</translation>
    </message>
    <message>
        <source>Turntable: no port given (pick one or type a path such as /dev/ttyUSB0).</source>
        <translation>转台：未指定端口（请选择一个或输入路径，例如 /dev/ttyUSB0）。</translation>
    </message>
    <message>
        <source>Gyro: no port given (pick one or type a path such as /dev/ttyUSB1).</source>
        <translation>陀螺：未指定端口（请选择一个或输入路径，例如 /dev/ttyUSB1）。</translation>
    </message>
    <message>
        <source>Turntable and gyro cannot share the port %1.</source>
        <translation>转台和陀螺不能共用端口 %1。</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>正在重连</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>%1 Hz, %2 samples, %3 dropped in %4 gaps</source>
        <translation>%1 Hz，%2 个采样，%4 处间断丢失 %3 个</translation>
    </message>
    <message>
        <source>no data</source>
        <translation>无数据</translation>
    </message>
    <message>
        <source>Recorded with</source>
        <translation>记录所用设备</translation>
    </message>
    <message>
        <source>Simulated bench: true heading %1°, seed %2, speed-up %3×</source>
        <translation>模拟台架：真实航向 %1°，种子 %2，加速 %3×</translation>
    </message>
    <message>
        <source>Gyro noise model: %1</source>
        <translation>陀螺噪声模型：%1</translation>
    </message>
    <message>
        <source>%1: %2 (protocol %3, port %4)</source>
        <translation>%1：%2（协议 %3，端口 %4）</translation>
    </message>
    <message>
        <source>not identified</source>
        <translation>未识别</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>已记录</translation>
    </message>
    <message>
        <source>Simulated model (no serial bench): true heading %1°, seed %2</source>
        <translation>模拟模型（无串口台架）：真实航向 %1°，种子 %2</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Open the port and ask which device answers (identify queries only: nothing moves). Start needs both devices connected.</source>
        <translation>打开端口并询问是哪台设备应答（仅识别查询：不会移动）。开始运行需要两台设备均已连接。</translation>
    </message>
    <message>
        <source>Turntable not connected: press Connect beside it first (Start creates no session and moves nothing until both devices are identified).</source>
        <translation>转台未连接：请先按其旁边的“连接”（在两台设备均被识别之前，开始不会创建会话，也不会移动任何东西）。</translation>
    </message>
    <message>
        <source>Gyro not connected: press Connect beside it first (Start creates no session and moves nothing until both devices are identified).</source>
        <translation>陀螺未连接：请先按其旁边的“连接”（在两台设备均被识别之前，开始不会创建会话，也不会移动任何东西）。</translation>
    </message>
    <message>
        <source>Identified ✓</source>
        <translation>已识别 ✓</translation>
    </message>
    <message>
        <source>no port given</source>
        <translation>未指定端口</translation>
    </message>
    <message>
        <source>asking %1…</source>
        <translation>正在询问 %1…</translation>
    </message>
    <message>
        <source>answers as %1, not %2: choose %1 above</source>
        <translation>以 %1 应答，而非 %2：请在上方选择 %1</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::EventText</name>
    <message>
        <source>plan &quot;%1&quot; (%2): %3 step(s), %4 s of gyro time</source>
        <translation>计划“%1”（%2）：%3 个步骤，陀螺时间 %4 s</translation>
    </message>
    <message>
        <source>homing the turntable</source>
        <translation>转台回零中</translation>
    </message>
    <message>
        <source>turntable homed (at %1 deg)</source>
        <translation>转台已回零（位于 %1°）</translation>
    </message>
    <message>
        <source>move to %1 deg</source>
        <translation>移动到 %1°</translation>
    </message>
    <message>
        <source>rotate at %1 deg/s</source>
        <translation>以 %1 °/s 旋转</translation>
    </message>
    <message>
        <source>stop rotation</source>
        <translation>停止旋转</translation>
    </message>
    <message>
        <source>warm-up done</source>
        <translation>预热完成</translation>
    </message>
    <message>
        <source>position %1/%2 at %3 deg done: %4 samples, mean %5 deg/s</source>
        <translation>位置 %1/%2（%3°）完成：%4 个样本，均值 %5 °/s</translation>
    </message>
    <message>
        <source>sigma %1 deg reached the target %2 deg: stopping early</source>
        <translation>sigma %1° 已达到目标 %2°：提前结束</translation>
    </message>
    <message>
        <source>%1: heading %2 deg, sigma %3 deg</source>
        <translation>%1：航向 %2°，sigma %3°</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>已被操作员中止</translation>
    </message>
    <message>
        <source>paused by the operator</source>
        <translation>已被操作员暂停</translation>
    </message>
    <message>
        <source>the experiment was closed</source>
        <translation>实验已关闭</translation>
    </message>
    <message>
        <source>the plan has no steps</source>
        <translation>计划没有步骤</translation>
    </message>
    <message>
        <source>repeating position %1/%2</source>
        <translation>重复位置 %1/%2</translation>
    </message>
    <message>
        <source>cannot resume yet: waiting for %1</source>
        <translation>尚无法继续：正在等待 %1</translation>
    </message>
    <message>
        <source>devices did not connect within %1 s: %2</source>
        <translation>设备未在 %1 s 内连接：%2</translation>
    </message>
    <message>
        <source>devices did not connect within %1 s</source>
        <translation>设备未在 %1 s 内连接</translation>
    </message>
    <message>
        <source>%1 on %2: the port opened, but nothing that arrived identified the device (wrong device, protocol or baud rate, or no device powered?)</source>
        <translation>%1（%2）：端口已打开，但收到的数据无法识别设备（设备、协议或波特率错误，或设备未上电？）</translation>
    </message>
    <message>
        <source>turntable did not finish homing within %1 s</source>
        <translation>转台未在 %1 s 内完成回零</translation>
    </message>
    <message>
        <source>turntable did not reach %1 deg within %2 s (at %3 deg)</source>
        <translation>转台未在 %2 s 内到达 %1°（位于 %3°）</translation>
    </message>
    <message>
        <source>gyro sample interval now %1 s (was %2 s): the output rate changed, no data lost</source>
        <translation>陀螺采样间隔现为 %1 s（原为 %2 s）：输出速率已改变，无数据丢失</translation>
    </message>
    <message>
        <source>gyro data gap of %1 s after t = %2 s (%3 sample(s) missing)</source>
        <translation>陀螺数据在 t = %2 s 后中断 %1 s（缺少 %3 个样本）</translation>
    </message>
    <message>
        <source>this dwell has lost %1 s of %2 s (repeated past %3 s)</source>
        <translation>本次驻留已丢失 %2 s 中的 %1 s（超过 %3 s 则重复）</translation>
    </message>
    <message>
        <source>this dwell has lost %1 s</source>
        <translation>本次驻留已丢失 %1 s</translation>
    </message>
    <message>
        <source>gyro data gaps: position %1/%2 lost %3 s of its %4 s dwell (limit %5 s) after %6 repeat(s) (at most %7, throwing away at most %8 s of gyro time)</source>
        <translation>陀螺数据中断：位置 %1/%2 在 %6 次重复后丢失了其 %4 s 驻留中的 %3 s（上限 %5 s）（最多 %7 次，最多丢弃 %8 s 陀螺时间）</translation>
    </message>
    <message>
        <source>check the gyro link</source>
        <translation>请检查陀螺连接</translation>
    </message>
    <message>
        <source>dwell lost %1 s to gaps (limit %2 s): repeating position %3/%4 (repeat %5 of at most %6)</source>
        <translation>驻留因数据中断丢失 %1 s（上限 %2 s）：重复位置 %3/%4（第 %5 次，最多 %6 次）</translation>
    </message>
    <message>
        <source>gyro: %1 short data gap(s) since t = %2 s: %3 sample(s), %4 s missing (the longest interval %5 s)</source>
        <translation>陀螺：自 t = %2 s 起 %1 次短暂数据中断：缺少 %3 个样本、%4 s（最长间隔 %5 s）</translation>
    </message>
    <message>
        <source>%1 lost while homing: %2</source>
        <translation>%1 在回零时丢失：%2</translation>
    </message>
    <message>
        <source>%1 lost: %2; waiting up to %3 s for it to come back</source>
        <translation>%1 丢失：%2；最多等待 %3 s 恢复</translation>
    </message>
    <message>
        <source>%1 did not come back within %2 s (%3)</source>
        <translation>%1 未在 %2 s 内恢复（%3）</translation>
    </message>
    <message>
        <source>%1 reconnected</source>
        <translation>%1 已重新连接</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>连接丢失</translation>
    </message>
    <message>
        <source>event log row skipped: %1</source>
        <translation>已跳过事件日志行：%1</translation>
    </message>
    <message>
        <source>sample row skipped: %1</source>
        <translation>已跳过样本行：%1</translation>
    </message>
    <message>
        <source>cannot record: %1</source>
        <translation>无法记录：%1</translation>
    </message>
    <message>
        <source>turntable: %1</source>
        <translation>转台：%1</translation>
    </message>
    <message>
        <source>gyro: %1</source>
        <translation>陀螺：%1</translation>
    </message>
    <message>
        <source>%1 on %2: %3</source>
        <translation>%1（%2）：%3</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>连接中</translation>
    </message>
    <message>
        <source>homing</source>
        <translation>回零</translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation>预热</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>移动</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>稳定</translation>
    </message>
    <message>
        <source>dwelling</source>
        <translation>驻留测量</translation>
    </message>
    <message>
        <source>computing</source>
        <translation>计算中</translation>
    </message>
    <message>
        <source>done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>gyro</source>
        <translation>陀螺</translation>
    </message>
    <message>
        <source>turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>positions</source>
        <translation>多位置</translation>
    </message>
    <message>
        <source>continuous</source>
        <translation>连续旋转</translation>
    </message>
    <message>
        <source>static</source>
        <translation>静态</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>four-position</source>
        <translation>四位置</translation>
    </message>
    <message>
        <source>two-position</source>
        <translation>二位置</translation>
    </message>
    <message>
        <source>kalman</source>
        <translation>卡尔曼</translation>
    </message>
    <message>
        <source>state</source>
        <comment>event kind</comment>
        <translation>状态</translation>
    </message>
    <message>
        <source>move</source>
        <comment>event kind</comment>
        <translation>移动</translation>
    </message>
    <message>
        <source>position</source>
        <comment>event kind</comment>
        <translation>位置</translation>
    </message>
    <message>
        <source>fault</source>
        <comment>event kind</comment>
        <translation>故障</translation>
    </message>
    <message>
        <source>recovery</source>
        <comment>event kind</comment>
        <translation>恢复</translation>
    </message>
    <message>
        <source>estimate</source>
        <comment>event kind</comment>
        <translation>估计</translation>
    </message>
    <message>
        <source>info</source>
        <comment>event kind</comment>
        <translation>信息</translation>
    </message>
    <message>
        <source>error</source>
        <comment>event kind</comment>
        <translation>错误</translation>
    </message>
    <message>
        <source>continuous rotation at %1x: the table angle is modelled from host timing, which a speed-up magnifies; expect a heading bias of degrees that the sigma does not include (run continuous plans at 5x or less)</source>
        <translation>以 %1 倍速连续旋转：转台角度由主机计时推算，加速会放大其误差；预计会有数度的航向偏差，且不包含在 sigma 中（连续旋转计划请以不超过 5 倍速运行）</translation>
    </message>
    <message>
        <source>turntable has no reference position: home it before measuring</source>
        <translation>转台没有参考位置：测量前请先回零</translation>
    </message>
    <message>
        <source>turntable controller is NOT REFERENCED: home it before measuring</source>
        <translation>转台控制器未回零：测量前请先回零</translation>
    </message>
    <message>
        <source>no reference position (home the device first) (%1)</source>
        <translation>没有参考位置（请先让设备回零）（%1）</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>已关闭</translation>
    </message>
    <message>
        <source>opening %1</source>
        <translation>正在打开 %1</translation>
    </message>
    <message>
        <source>gave up after %1 s: %2</source>
        <translation>%1 s 后放弃：%2</translation>
    </message>
    <message>
        <source>%1; retry %2 in %3 s</source>
        <translation>%1；%3 s 后第 %2 次重试</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::HeadingConvergencePlot</name>
    <message>
        <source>Heading (°)</source>
        <translation>航向（°）</translation>
    </message>
    <message>
        <source>1σ (°)</source>
        <translation>1σ（°）</translation>
    </message>
    <message>
        <source>Elapsed time (h:mm:ss)</source>
        <translation>已用时间（h:mm:ss）</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>Estimate ± 1σ</source>
        <translation>估计值 ± 1σ</translation>
    </message>
    <message>
        <source>Estimator 1σ</source>
        <translation>估计器 1σ</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>True heading (sim.)</source>
        <translation>真实航向（仿真）</translation>
    </message>
    <message>
        <source>Planner σ</source>
        <translation>规划器 σ</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::ManualControl</name>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>◀ Jog −</source>
        <translation>◀ 点动 −</translation>
    </message>
    <message>
        <source>Jog + ▶</source>
        <translation>点动 + ▶</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>转到</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>回零</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Step:</source>
        <translation>步长：</translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation>角度：</translation>
    </message>
    <message>
        <source>error: %1</source>
        <translation>错误：%1</translation>
    </message>
    <message>
        <source>the run holds the turntable</source>
        <translation>运行正在占用转台</translation>
    </message>
    <message>
        <source>no turntable port given (Devices panel)</source>
        <translation>未指定转台端口（设备面板）</translation>
    </message>
    <message>
        <source>connected: %1</source>
        <translation>已连接：%1</translation>
    </message>
    <message>
        <source>at %1</source>
        <translation>位于 %1</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>connecting to the %1 turntable on %2</source>
        <translation>正在连接 %2 上的 %1 转台</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <source>%1 refused: the turntable is not connected</source>
        <translation>%1 被拒绝：转台未连接</translation>
    </message>
    <message>
        <source>jog</source>
        <translation>点动</translation>
    </message>
    <message>
        <source>jog by %1</source>
        <translation>点动 %1</translation>
    </message>
    <message>
        <source>home</source>
        <translation>回零</translation>
    </message>
    <message>
        <source>go to</source>
        <translation>转到</translation>
    </message>
    <message>
        <source>move to %1</source>
        <translation>移动到 %1</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Turntable: no port set (Devices panel, hardware)</source>
        <translation>转台：未设置端口（设备面板，硬件）</translation>
    </message>
    <message>
        <source>Turntable: %1 on %2</source>
        <translation>转台：%1（%2）</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PlanPanel</name>
    <message>
        <source>Custom</source>
        <translation>自定义</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <source>Load a plan JSON file</source>
        <translation>加载计划 JSON 文件</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Save this plan as JSON</source>
        <translation>将此计划保存为 JSON</translation>
    </message>
    <message>
        <source>Positions</source>
        <translation>多位置</translation>
    </message>
    <message>
        <source>Continuous rotation</source>
        <translation>连续旋转</translation>
    </message>
    <message>
        <source>Static (Allan)</source>
        <translation>静态（Allan）</translation>
    </message>
    <message>
        <source>e.g. 0, 90, 180, 270</source>
        <translation>例如 0, 90, 180, 270</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>正向</translation>
    </message>
    <message>
        <source>Forward then back</source>
        <translation>先正向后反向</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>run the whole plan</source>
        <translation>运行完整计划</translation>
    </message>
    <message>
        <source>Stop early once the live 1σ reaches this.</source>
        <translation>实时 1σ 达到此值时提前停止。</translation>
    </message>
    <message>
        <source>End settling once the rate is steady</source>
        <translation>角速度稳定后结束稳定等待</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>名称：</translation>
    </message>
    <message>
        <source>Scheme:</source>
        <translation>方案：</translation>
    </message>
    <message>
        <source>Positions (°):</source>
        <translation>位置（°）：</translation>
    </message>
    <message>
        <source>Dwell per position:</source>
        <translation>每个位置驻留时间：</translation>
    </message>
    <message>
        <source>Settle after move:</source>
        <translation>转动后稳定时间：</translation>
    </message>
    <message>
        <source>Sweeps:</source>
        <translation>扫描次数：</translation>
    </message>
    <message>
        <source>Order:</source>
        <translation>顺序：</translation>
    </message>
    <message>
        <source>Rotation rate:</source>
        <translation>转台转速：</translation>
    </message>
    <message>
        <source>Revolutions:</source>
        <translation>圈数：</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>时长：</translation>
    </message>
    <message>
        <source>Warm-up:</source>
        <translation>预热：</translation>
    </message>
    <message>
        <source>Stop at σ:</source>
        <translation>在 σ 处停止：</translation>
    </message>
    <message>
        <source> ° N</source>
        <translation> ° N</translation>
    </message>
    <message>
        <source>Site latitude, north positive.</source>
        <translation>站点纬度，北纬为正。</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose the folder sessions are recorded into</source>
        <translation>选择记录会话的文件夹</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>纬度：</translation>
    </message>
    <message>
        <source>Record into:</source>
        <translation>记录到：</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>打开计划</translation>
    </message>
    <message>
        <source>Plans (*.json)</source>
        <translation>计划 (*.json)</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>保存计划</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Record sessions into</source>
        <translation>将会话记录到</translation>
    </message>
    <message>
        <source>Positions: &quot;%1&quot; is not a number (write angles in degrees, separated by commas).</source>
        <translation>位置：“%1”不是数字（请以度为单位填写角度，用逗号分隔）。</translation>
    </message>
    <message>
        <source>Static recording of %1 (h:mm:ss) for the Allan deviation: no heading.</source>
        <translation>用于 Allan 方差的 %1（h:mm:ss）静态记录：不计算航向。</translation>
    </message>
    <message>
        <source>Sensor %1, %2: σ ≈ %3° after %4 (h:mm:ss); %5° needs %6.</source>
        <translation>传感器 %1，%2：%4（h:mm:ss）后 σ ≈ %3°；达到 %5° 需要 %6。</translation>
    </message>
    <message>
        <source>closed form</source>
        <translation>闭式解</translation>
    </message>
    <message>
        <source>covariance model</source>
        <translation>协方差模型</translation>
    </message>
    <message>
        <source>Sensor %1, %2: σ ≈ %3° after %4 (h:mm:ss); this plan never reaches %5°.</source>
        <translation>传感器 %1，%2：%4 (h:mm:ss) 后 σ ≈ %3°；此计划永远达不到 %5°。</translation>
    </message>
    <message>
        <source>Plan of the replayed session</source>
        <translation>回放会话的计划</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>（无名称）</translation>
    </message>
    <message>
        <source>Latitude: %1° N</source>
        <translation>纬度：北纬 %1°</translation>
    </message>
    <message>
        <source>Assumes %1 horizontal gyro axes fused (x and y).</source>
        <translation>假设融合 %1 个水平陀螺轴（x 和 y）。</translation>
    </message>
    <message>
        <source>Assumes the x axis alone: this plan&apos;s estimator uses one of the %1 horizontal gyro axes.</source>
        <translation>假设仅用 x 轴：此方案的估计器只使用 %1 个水平陀螺轴中的一个。</translation>
    </message>
    <message>
        <source>Assumes one gyro axis.</source>
        <translation>假设一个陀螺轴。</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PlanText</name>
    <message>
        <source>Carousel 30 deg/s</source>
        <translation>30 °/s 连续旋转</translation>
    </message>
    <message>
        <source>Carousel 30 deg/s, alternating</source>
        <translation>30 °/s 连续旋转（交替换向）</translation>
    </message>
    <message>
        <source>Continuous rotation</source>
        <translation>连续旋转</translation>
    </message>
    <message>
        <source>Forward-back 8-position</source>
        <translation>8 位置往返</translation>
    </message>
    <message>
        <source>Four-position</source>
        <translation>四位置</translation>
    </message>
    <message>
        <source>Maytagging (180 deg flips)</source>
        <translation>Maytagging（180° 翻转）</translation>
    </message>
    <message>
        <source>Static 1-hour Allan run</source>
        <translation>1 小时静态 Allan 测量</translation>
    </message>
    <message>
        <source>36-position (Liu et al. 2014)</source>
        <translation>36 位置（Liu 等，2014）</translation>
    </message>
    <message>
        <source>Two-position (paper eq. 9)</source>
        <translation>二位置（论文式 9）</translation>
    </message>
    <message>
        <source>Carouseling at 30 deg/s (5 revolutions a minute) for 2 h in one direction: the Earth signal at 1/12 Hz, far above the bias&apos;s 1/f corner. A leak of the table rate through misalignment stays in the bias; a once-per-revolution wobble in proportion to the rate cannot be told from the heading (METHOD.md section 3.5).</source>
        <translation>以 30 °/s（每分钟 5 圈）单向连续旋转 2 h：地球信号位于 1/12 Hz，远高于零偏的 1/f 拐点。失准导致的转台角速率泄漏留在零偏中；与转速成比例的每圈一次摆动无法与航向区分（METHOD.md 第 3.5 节）。</translation>
    </message>
    <message>
        <source>Carouseling at 30 deg/s for 2 h, the direction reversed every 2 revolutions: the table-rate leak and a once-per-revolution wobble change sign with the direction and are fitted apart from the bias and the heading (METHOD.md section 3.5); each reversal leaves about 2 s of ramp out of the fit (7 % of the time at this reversal rate; plan recommends the fewest reversals that keep it under 5 %).</source>
        <translation>以 30 °/s 连续旋转 2 h，每 2 圈换向一次：转台角速率泄漏和每圈一次的摆动随方向变号，可与零偏和航向分开拟合（METHOD.md 第 3.5 节）；每次换向约有 2 s 的加减速段不参与拟合（按此换向频率占 7 % 的时间；plan 推荐使其低于 5 % 的最少换向次数）。</translation>
    </message>
    <message>
        <source>Carouseling at 6 deg/s (one revolution a minute) for 60 revolutions: the heading from every sample, no settling wasted.</source>
        <translation>以 6 °/s（每分钟 1 圈）连续旋转 60 圈：每个样本都用于求航向，不浪费稳定时间。</translation>
    </message>
    <message>
        <source>8 positions 45 deg apart, forward then back, 2 min each: a linear bias drift cancels.</source>
        <translation>8 个位置，间隔 45°，先正向后反向，每个 2 min：线性零偏漂移相互抵消。</translation>
    </message>
    <message>
        <source>0/90/180/270 deg, 5 min each: atan2 of the differences, no latitude needed.</source>
        <translation>0/90/180/270°，每个 5 min：对差值取 atan2，无需纬度。</translation>
    </message>
    <message>
        <source>Maytagging: the axis flipped 180 deg back and forth with short dwells, 0/180 then 90/270, for about 2 h; each flip pair differences out the bias over seconds, and the two pairs give both components of the heading (GLS fit with the sensor&apos;s noise model).</source>
        <translation>Maytagging：以短驻留将敏感轴来回翻转 180°，先 0/180 再 90/270，约 2 h；每对翻转在数秒内差分消除零偏，两组翻转给出航向的两个分量（使用传感器噪声模型的 GLS 拟合）。</translation>
    </message>
    <message>
        <source>The table stays put for one hour: input for the Allan deviation and the noise model.</source>
        <translation>转台静止一小时：用于 Allan 偏差和噪声模型。</translation>
    </message>
    <message>
        <source>36 positions 10 deg apart, 180 s each (about 2 h), as in the paper&apos;s experiment; analysed with the linear least-squares fit.</source>
        <translation>36 个位置，间隔 10°，每个 180 s（约 2 h），与论文实验相同；用线性最小二乘拟合分析。</translation>
    </message>
    <message>
        <source>0 and 180 deg, 30 min each. For comparison only: needs the latitude exactly and cannot tell east from west.</source>
        <translation>0° 和 180°，每个 30 min。仅供比较：需要精确的纬度，且无法区分东西。</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PlotWidget</name>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>无法写入 %1</translation>
    </message>
    <message>
        <source>Save as PNG…</source>
        <translation>另存为 PNG…</translation>
    </message>
    <message>
        <source>Save plot as PNG</source>
        <translation>将图表保存为 PNG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Save plot</source>
        <translation>保存图表</translation>
    </message>
    <message>
        <source>Save data as CSV…</source>
        <translation>将数据另存为 CSV…</translation>
    </message>
    <message>
        <source>Save plot data as CSV</source>
        <translation>将图表数据保存为 CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PredictionPlot</name>
    <message>
        <source>Total time (h:mm)</source>
        <translation>总时间（h:mm）</translation>
    </message>
    <message>
        <source>Predicted 1σ (°)</source>
        <translation>预测 1σ（°）</translation>
    </message>
    <message>
        <source>Predicted σ</source>
        <translation>预测 σ</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>Plan end</source>
        <translation>计划结束</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::RateAnglePlot</name>
    <message>
        <source>°/h</source>
        <translation>°/h</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>Mean rate (%1)</source>
        <translation>平均角速度（%1）</translation>
    </message>
    <message>
        <source>Residual (%1)</source>
        <translation>残差（%1）</translation>
    </message>
    <message>
        <source>Table angle (°)</source>
        <translation>转台角度（°）</translation>
    </message>
    <message>
        <source>Raw dwell samples</source>
        <translation>驻留原始采样</translation>
    </message>
    <message>
        <source>Position mean ± 95 %</source>
        <translation>位置均值 ± 95 %</translation>
    </message>
    <message>
        <source>Fitted sinusoid</source>
        <translation>拟合正弦曲线</translation>
    </message>
    <message>
        <source>Rate (%1)</source>
        <translation>角速率（%1）</translation>
    </message>
    <message>
        <source>Resid. (%1)</source>
        <translation>残差（%1）</translation>
    </message>
    <message>
        <source>x: mean ± 95 %</source>
        <translation>x：位置均值 ± 95 %</translation>
    </message>
    <message>
        <source>x: fitted sinusoid</source>
        <translation>x：拟合正弦曲线</translation>
    </message>
    <message>
        <source>y: mean ± 95 %</source>
        <translation>y：位置均值 ± 95 %</translation>
    </message>
    <message>
        <source>y: fitted sinusoid</source>
        <translation>y：拟合正弦曲线</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::RateTimePlot</name>
    <message>
        <source>Filtered (%1)</source>
        <translation>滤波后 (%1)</translation>
    </message>
    <message>
        <source>Temperature (°C)</source>
        <translation>温度 (°C)</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>°/h</source>
        <translation>°/h</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>Gyro time (h:mm:ss)</source>
        <translation>陀螺时间（h:mm:ss）</translation>
    </message>
    <message>
        <source>Rate (%1)</source>
        <translation>角速度（%1）</translation>
    </message>
    <message>
        <source>Table angle (°)</source>
        <translation>转台角度（°）</translation>
    </message>
    <message>
        <source>Raw rate</source>
        <translation>原始角速度</translation>
    </message>
    <message>
        <source>Filtered rate</source>
        <translation>滤波角速度</translation>
    </message>
    <message>
        <source>Table angle</source>
        <translation>转台角度</translation>
    </message>
    <message>
        <source>Moving</source>
        <translation>转动中</translation>
    </message>
    <message>
        <source>Settling</source>
        <translation>稳定中</translation>
    </message>
    <message>
        <source>Dwell</source>
        <translation>驻留</translation>
    </message>
    <message>
        <source>x gyro (%1)</source>
        <translation>x 陀螺 (%1)</translation>
    </message>
    <message>
        <source>y gyro (%1)</source>
        <translation>y 陀螺 (%1)</translation>
    </message>
    <message>
        <source>z gyro (%1)</source>
        <translation>z 陀螺 (%1)</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::SerialConsole</name>
    <message>
        <source>no flow control</source>
        <translation>无流控</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>&gt; what was sent, &lt; what came back</source>
        <translation>&gt; 为发送内容，&lt; 为返回内容</translation>
    </message>
    <message>
        <source>command, e.g. /1 get pos  (escapes: \r \n \xNN)</source>
        <translation>命令，例如 /1 get pos  （转义：\r \n \xNN）</translation>
    </message>
    <message>
        <source>no line end</source>
        <translation>无行结束符</translation>
    </message>
    <message>
        <source>Appended to each line sent</source>
        <translation>附加到发送的每一行</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>发送</translation>
    </message>
    <message>
        <source>port closed: %1</source>
        <translation>端口已关闭：%1</translation>
    </message>
    <message>
        <source>the run holds the port</source>
        <translation>运行正在占用端口</translation>
    </message>
    <message>
        <source>no port given for the %1 (Devices panel)</source>
        <translation>未为%1指定端口（设备面板）</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>opened %1 at %2 baud</source>
        <translation>已以 %2 波特打开 %1</translation>
    </message>
    <message>
        <source>closed %1</source>
        <translation>已关闭 %1</translation>
    </message>
    <message>
        <source>open the port first</source>
        <translation>请先打开端口</translation>
    </message>
    <message>
        <source>write to %1 failed: %2</source>
        <translation>写入 %1 失败：%2</translation>
    </message>
    <message>
        <source>no port set</source>
        <translation>未设置端口</translation>
    </message>
    <message>
        <source>%1 at %2 baud</source>
        <translation>%1，%2 波特</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>a lone \ at the end (write \\ for a backslash)</source>
        <translation>末尾有单独的 \（反斜杠请写作 \\）</translation>
    </message>
    <message>
        <source>\x needs two hex digits (\x05)</source>
        <translation>\x 需要两位十六进制数字（\x05）</translation>
    </message>
    <message>
        <source>unknown escape \%1 (use \r \n \t \\ \xNN)</source>
        <translation>未知转义 \%1（请使用 \r \n \t \\ \xNN）</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::TableAngleReadout</name>
    <message>
        <source>clock latency %1 ms</source>
        <translation>时钟延迟 %1 ms</translation>
    </message>
    <message>
        <source>clock latency –</source>
        <translation>时钟延迟 –</translation>
    </message>
    <message>
        <source>table angle: commanded · %1</source>
        <translation>转台角度：指令值 · %1</translation>
    </message>
    <message>
        <source>table angle: measured %1 % · %2</source>
        <translation>转台角度：实测 %1 % · %2</translation>
    </message>
    <message>
        <source>Rotating samples whose table angle came from the turntable&apos;s position replies: %1 % (fitted through the replies around them: %2 %), %3 replies placed on the gyro clock. The clock model&apos;s latency is how far behind the freshest arrivals a gyro sample typically reaches the computer.</source>
        <translation>旋转期间转台角度来自转台位置应答的样本：%1 %（由其前后的应答拟合：%2 %），已将 %3 个应答置于陀螺时钟上。时钟模型的延迟表示陀螺样本通常比最早到达的样本晚多久到达计算机。</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::UiLanguage</name>
    <message>
        <source>System</source>
        <translation>跟随系统</translation>
    </message>
</context>
</TS>
