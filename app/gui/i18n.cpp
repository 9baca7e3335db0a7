#include "app/gui/i18n.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace romscope::app {
namespace {

using Pair = std::pair<std::string_view, std::string_view>;

// Sorted by the English text at first use (lookups binary-search a sorted copy).
constexpr std::array kTable = {
    Pair{"% of normal", "占正常值%"},
    Pair{"Back to the emulator", "返回仿真器"},
    Pair{"Built-in emulator", "内置仿真器"},
    Pair{"CRC errors", "CRC 错误"},
    Pair{"Capture neutral", "采集中立位"},
    Pair{"Capture the neutral pose and start the exam as soon as frames arrive",
         "收到数据后自动采集中立位并开始检查"},
    Pair{"Capture the neutral pose first (Exam panel)", "请先采集中立位（检查面板）"},
    Pair{"Connect", "连接"},
    Pair{"Device", "设备"},
    Pair{"Exam", "检查"},
    Pair{"Fit view", "适配视图"},
    Pair{"Gimbal lock: the first and third angles are not separable",
         "万向节锁：第一与第三角无法分离"},
    Pair{"ISB preset", "ISB 预设"},
    Pair{"Language", "语言"},
    Pair{"Live angles", "实时角度"},
    Pair{"Load", "加载"},
    Pair{"Markers", "标记点"},
    Pair{"Near gimbal lock: margin", "接近万向节锁：余量"},
    Pair{"No angle: a carrier has fewer than 3 markers", "无角度：某载体可见标记点少于 3 个"},
    Pair{"Open", "打开"},
    Pair{"Pause", "暂停"},
    Pair{"Pause replay", "暂停回放"},
    Pair{"Play", "播放"},
    Pair{"Plots", "曲线"},
    Pair{"ROM arc", "活动度弧"},
    Pair{"Record", "录制"},
    Pair{"Recording", "录制"},
    Pair{"Replay", "回放"},
    Pair{"Replay opens a recording with a timeline", "回放可按时间轴拖动录制文件"},
    Pair{"Reset view", "重置视图"},
    Pair{"Restart emulator", "重启仿真器"},
    Pair{"Resume", "继续"},
    Pair{"Scan ports", "扫描串口"},
    Pair{"Serial port", "串口"},
    Pair{"Slow motion: replay a recording at 0.1× to 0.5× (Recording panel)",
         "慢动作：以 0.1× 至 0.5× 回放录制（录制面板）"},
    Pair{"Start exam", "开始检查"},
    Pair{"Stop exam", "停止检查"},
    Pair{"Stop recording", "停止录制"},
    Pair{"TCP", "TCP"},
    Pair{"Teaching", "教学"},
    Pair{"View", "视图"},
    Pair{"ambiguous labeling (symmetric layout?)", "标记识别有歧义（布局对称？）"},
    Pair{"ankle", "踝"},
    Pair{"automatic", "自动"},
    Pair{"axes", "坐标轴"},
    Pair{"carriers JSON file", "载体定义 JSON 文件"},
    Pair{"carriers loaded", "个载体已加载"},
    Pair{"click a chart or press Space to pause", "点击曲线或按空格暂停"},
    Pair{"connecting", "连接中"},
    Pair{"distal", "远端"},
    Pair{"distance error", "间距误差"},
    Pair{"dropped", "丢帧"},
    Pair{"elbow", "肘"},
    Pair{"finished", "已结束"},
    Pair{"fit residual", "拟合残差"},
    Pair{"frame", "帧号"},
    Pair{"frames", "帧"},
    Pair{"ghost", "中立位虚影"},
    Pair{"gimbal lock", "万向节锁"},
    Pair{"gimbal margin", "万向节余量"},
    Pair{"hip", "髋"},
    Pair{"hold still · motion", "请保持静止 · 运动"},
    Pair{"ill-conditioned: visible markers nearly collinear", "病态：可见标记点接近共线"},
    Pair{"joint", "关节"},
    Pair{"knee", "膝"},
    Pair{"labels", "标签"},
    Pair{"left", "左"},
    Pair{"link lost", "连接中断"},
    Pair{"margin", "余量"},
    Pair{"marker", "标记点"},
    Pair{"marker(s) out of the measurement volume", "个标记点超出测量范围"},
    Pair{"markers occluded", "个标记点被遮挡"},
    Pair{"measuring", "测量中"},
    Pair{"min / max", "最小 / 最大"},
    Pair{"motion", "运动"},
    Pair{"neck", "颈"},
    Pair{"neutral ready · stillness", "中立位就绪 · 静止度"},
    Pair{"no /dev/serial/by-id, ttyUSB or ttyACM", "未找到 /dev/serial/by-id、ttyUSB 或 ttyACM"},
    Pair{"no neutral yet", "尚无中立位"},
    Pair{"normal", "正常值"},
    Pair{"normal range", "正常范围"},
    Pair{"not seen", "未看到"},
    Pair{"of", "/"},
    Pair{"paper Z-Y-X", "论文 Z-Y-X"},
    Pair{"paused: drag or scroll to move back in time", "已暂停：拖动或滚动查看历史"},
    Pair{"proximal", "近端"},
    Pair{"rate", "频率"},
    Pair{"reconnecting", "重新连接中"},
    Pair{"reconnects", "重连"},
    Pair{"residual", "残差"},
    Pair{"residual jump: marker or carrier slipped?", "残差突增：标记点或载体滑动？"},
    Pair{"resyncs", "重同步"},
    Pair{"right", "右"},
    Pair{"seconds shown", "显示秒数"},
    Pair{"shoulder", "肩"},
    Pair{"single carrier (paper)", "单载体（论文）"},
    Pair{"speed", "速度"},
    Pair{"stopped", "已停止"},
    Pair{"the recording was cut off at the end", "录制文件末尾被截断"},
    Pair{"timeouts", "超时"},
    Pair{"tracking", "跟踪中"},
    Pair{"two carriers (ISB)", "双载体（ISB）"},
    Pair{"unassigned strays (phantoms, other objects)", "个未分配的散点（伪影或其他物体）"},
    Pair{"visibility (4 s)", "可见性（4 秒）"},
    Pair{"volume", "测量范围"},
    Pair{"waist", "腰"},
    Pair{"wrist", "腕"},
    Pair{"tracker", "跟踪器"},
    Pair{"drag: rotate  right-drag: pan  wheel: zoom  double-click: reset",
         "拖动：旋转  右键拖动：平移  滚轮：缩放  双击：复位"},
    Pair{"display", "显示"},
    Pair{"latency", "延迟"},
    Pair{"flexion", "屈曲"},
    Pair{"extension", "伸展"},
    Pair{"varus", "内翻"},
    Pair{"valgus", "外翻"},
    Pair{"pronation", "旋前"},
    Pair{"supination", "旋后"},
    Pair{"right lateral flexion", "右侧屈"},
    Pair{"left lateral flexion", "左侧屈"},
    Pair{"right rotation", "右旋"},
    Pair{"left rotation", "左旋"},
    Pair{"adduction", "内收"},
    Pair{"abduction", "外展"},
    Pair{"internal rotation", "内旋"},
    Pair{"external rotation", "外旋"},
    Pair{"ulnar deviation", "尺偏"},
    Pair{"radial deviation", "桡偏"},
    Pair{"inversion", "内翻"},
    Pair{"eversion", "外翻"},
    Pair{"dorsiflexion", "背屈"},
    Pair{"plantarflexion", "跖屈"},
    // Calibration panel
    Pair{"Calibration", "标定"},
    Pair{"Clear", "清除"},
    Pair{"anatomical", "解剖零位"},
    Pair{"angles: anatomical (ISB), calibrated", "角度：解剖坐标系（ISB），已标定"},
    Pair{"calibration file (CAL.json)", "标定文件 (CAL.json)"},
    Pair{"carrier", "载体"},
    Pair{"gate", "门限"},
    Pair{"misalignment", "偏差角"},
    Pair{"not applied", "未应用"},
    Pair{"segment", "节段"},
    Pair{"static pose", "静态姿势"},
    Pair{"static", "静态"},
    Pair{"zero", "零位"},
    Pair{"No calibration: angles are read on the carriers' own axes, relative to the neutral. "
         "Make one with romscope calibrate.",
         "未标定：角度按载体自身坐标轴、相对中立位读取。可用 romscope calibrate 生成标定。"},
    Pair{"pelvis", "骨盆"},
    Pair{"thorax", "胸廓"},
    Pair{"head", "头"},
    Pair{"humerus", "肱骨"},
    Pair{"forearm", "前臂"},
    Pair{"hand", "手"},
    Pair{"femur", "股骨"},
    Pair{"tibia", "胫骨"},
    Pair{"foot", "足"},
    Pair{"Calibrate with a pointer", "用探针标定"},
    Pair{"Compute calibration", "计算标定"},
    Pair{"Digitise now", "立即采点"},
    Pair{"Finish pivot", "完成枢轴标定"},
    Pair{"Hip, shoulder: circles of the limb (hip centre by SCoRE). Knee, elbow: flexion and "
         "extension (axis by SARA). At least 20° of motion, 45° is better.",
         "髋、肩：肢体画圈（SCoRE 求关节中心）。膝、肘：屈伸（SARA 求轴）。活动至少 20°，45° "
         "更好。"},
    Pair{"Pivot again", "重新枢轴标定"},
    Pair{"Pivot the pointer", "探针枢轴标定"},
    Pair{"Record functional movement", "录制功能运动"},
    Pair{"Rest the tip in a divot and turn the pointer about two axes for 15 s.",
         "将针尖置于凹槽内，绕两个轴转动探针 15 秒。"},
    Pair{"Save", "保存"},
    Pair{"Stop recording##functional", "停止录制##functional"},
    Pair{"Stop", "停止"},
    Pair{"Use", "使用"},
    Pair{"calibration computed and applied", "已计算并应用标定"},
    Pair{"frames", "帧"},
    Pair{"guided", "引导"},
    Pair{"hold still", "保持不动"},
    Pair{"pointer file (JSON)", "探针文件 (JSON)"},
    Pair{"pointer not seen", "未见探针"},
    Pair{"pointer seen", "探针可见"},
    Pair{"save as (CAL.json)", "另存为 (CAL.json)"},
    Pair{"saved", "已保存"},
    Pair{"Emulator: the examiner calibrates", "仿真器：由检查者完成标定"},
    Pair{"following the examiner: pivot, landmarks, functional movement",
         "跟随检查者：枢轴标定、采集解剖标志点、功能运动"},
    Pair{"pointer landmarks", "探针采集的标志点"},
};

const std::array<Pair, kTable.size()>& sortedTable() {
  static const auto sorted = [] {
    auto t = kTable;
    std::sort(t.begin(), t.end(), [](const Pair& a, const Pair& b) { return a.first < b.first; });
    return t;
  }();
  return sorted;
}

}  // namespace

std::span<const std::pair<std::string_view, std::string_view>> translationTable() {
  return kTable;
}

const char* Translator::operator()(const char* english) const {
  if (language_ == Language::English) return english;
  const auto& t = sortedTable();
  const std::string_view key(english);
  const auto it = std::lower_bound(t.begin(), t.end(), key,
                                   [](const Pair& p, std::string_view k) { return p.first < k; });
  // the table's strings are literals, so .data() is NUL-terminated
  return it != t.end() && it->first == key ? it->second.data() : english;
}

std::string Translator::window(const char* english, const char* id) const {
  return std::string((*this)(english)) + id;
}

}  // namespace romscope::app
