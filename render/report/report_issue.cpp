#include "render/report/report_issue.h"

#include "core/io/output_file.h"
#include "core/io/sha256.h"
#include "core/sign/pdf_signature.h"

namespace romscope::report {

IssuedReport issueReport(Store& store, ReportInput in, const sign::SigningKey& key,
                         const std::string& pdf_path) {
  in.signer_subject = key.subject();
  in.signer_fingerprint = key.fingerprint();
  sign::SignatureRequest request;
  request.signing_time = in.generated_at;
  request.name = !in.settings.examiner.empty() ? in.settings.examiner
                 : in.exams.empty()            ? std::string()
                                               : in.exams.front().exam.examiner;
  request.location = in.settings.institution;
  IssuedReport issued;
  request.reason = "romscope exam report, exam";
  for (const ReportExam& x : in.exams) {
    request.reason += " " + std::to_string(x.exam.id);
    issued.exam_ids.push_back(x.exam.id);
  }
  const std::string pdf = sign::signPdf(renderExamReport(in), key, request);
  issued.pdf_sha256 = sha256Hex(pdf);
  issued.issued_at = in.generated_at;
  issued.data_sha256 = in.data_sha256;
  issued.signer_sha256 = key.fingerprint();
  AtomicOutputFile out(pdf_path);
  out.write(pdf);
  out.flush();
  store.recordIssuedReport(issued);
  out.commit();
  return issued;
}

}  // namespace romscope::report
