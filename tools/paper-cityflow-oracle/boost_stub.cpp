// Minimal stand-ins for the Boost 1.58 thread and system symbols the 2019 module calls, over pthreads (it runs
// one worker thread per engine). Not Boost: just enough for the module to start and join its threads.
#include <pthread.h>
#include <map>
#include <mutex>
namespace boost {
namespace detail {
struct thread_data_base {
  virtual ~thread_data_base();
  virtual void run() = 0;
  virtual void notify_all_at_thread_exit(void*, void*);
};
thread_data_base::~thread_data_base() {}
void thread_data_base::notify_all_at_thread_exit(void*, void*) {}
thread_data_base* get_current_thread_data() { return nullptr; }
}  // namespace detail
namespace this_thread { void interruption_point() {} }
class thread {
 public:
  bool start_thread_noexcept();
  bool join_noexcept();
  void detach();
  unsigned long native_handle();
  detail::thread_data_base* info;
  void* control;
};
namespace {
std::mutex m;
std::map<void*, pthread_t> threads;
void* trampoline(void* p) { static_cast<detail::thread_data_base*>(p)->run(); return nullptr; }
}
bool thread::start_thread_noexcept() {
  pthread_t t;
  if (pthread_create(&t, nullptr, trampoline, info) != 0) return false;
  std::lock_guard<std::mutex> g(m);
  threads[info] = t;
  return true;
}
bool thread::join_noexcept() {
  pthread_t t;
  { std::lock_guard<std::mutex> g(m); auto it = threads.find(info); if (it == threads.end()) return false; t = it->second; threads.erase(it); }
  pthread_join(t, nullptr);
  return true;
}
void thread::detach() {}
unsigned long thread::native_handle() { std::lock_guard<std::mutex> g(m); auto it = threads.find(info); return it == threads.end() ? 0 : it->second; }
namespace system {
class error_category { public: virtual ~error_category() {} };
struct dummy_category : error_category {};
static dummy_category cat;
const error_category& system_category() noexcept { return cat; }
const error_category& generic_category() noexcept { return cat; }
}
}  // namespace boost
