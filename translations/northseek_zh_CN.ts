<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>MainWindow</name>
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
        <source>The language changes at the next start.</source>
        <translation>语言将在下次启动时更改。</translation>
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
        <source>ARW %1 °/√h, bias instability %2 °/h</source>
        <translation>ARW %1 °/√h，零偏不稳定性 %2 °/h</translation>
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
        <source>&lt; %1 (not resolved)</source>
        <translation>&lt; %1（未分辨）</translation>
    </message>
    <message>
        <source>ARW  N = %1 °/√h</source>
        <translation>ARW  N = %1 °/√h</translation>
    </message>
    <message>
        <source>Bias instability  B = %1 °/h</source>
        <translation>零偏不稳定性  B = %1 °/h</translation>
    </message>
    <message>
        <source>RRW  K = %1 °/h/√h</source>
        <translation>RRW  K = %1 °/h/√h</translation>
    </message>
    <message>
        <source>Quantization  Q = %1 °</source>
        <translation>量化  Q = %1 °</translation>
    </message>
    <message>
        <source>Rate ramp  R = %1 °/h²</source>
        <translation>速率斜坡  R = %1 °/h²</translation>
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
</context>
<context>
    <name>northseek::widgets::RateTimePlot</name>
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
</context>
</TS>
